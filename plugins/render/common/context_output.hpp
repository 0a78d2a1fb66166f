#pragma once
// Renders one Context2D item offscreen (an X server is needed: x_display.hpp) on a white
// background and writes it as PNG and/or vector SVG (gl2ps exports Context2D lines and text
// as SVG elements; ../shared/howto/graphics-on-this-machine.md).
#include <filesystem>
#include <string>

class vtkContextItem;
class vtkRenderWindow;

namespace kinelab_draw {

/// Renders `item` in a `width_px` x `height_px` window and writes a PNG at `png_path` and an
/// SVG titled `title` at `svg_path`, each only when its path is not empty. Throws
/// kinelab::DataError when VTK cannot write a file.
void render_context_item(vtkContextItem* item, int width_px, int height_px, const std::filesystem::path& png_path,
                         const std::filesystem::path& svg_path, const std::string& title);

/// Writes what `window` shows (rendered) as a PNG. Throws kinelab::DataError when VTK cannot.
void write_window_png(vtkRenderWindow* window, const std::filesystem::path& png_path);

/// Writes what `window` shows as an SVG titled `title` with gl2ps (Context2D and chart items
/// as vectors). Throws kinelab::DataError when gl2ps writes nothing.
void write_window_svg(vtkRenderWindow* window, const std::filesystem::path& svg_path, const std::string& title);

}  // namespace kinelab_draw
