#pragma once
// Output of Context2D items on a white background: an offscreen OpenGL window (an X server
// is needed: x_display.hpp) for vector SVG (gl2ps exports Context2D lines and text as SVG
// elements; ../shared/howto/graphics-on-this-machine.md) and render.plot's charts, the PNG
// writer, and render_context_item, whose PNG is painted on the CPU (raster_painter.hpp).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "rgb_image.hpp"

class vtkContextItem;
class vtkRenderWindow;

namespace kinelab_draw {

/// An offscreen window that shows one Context2D item on white. It is kept and rendered again
/// for every frame of an animation: building the window, its OpenGL context and the
/// item's fonts once costs more than drawing a frame.
class ContextWindow {
 public:
  /// `multisamples`: samples a pixel for antialiasing (8 for stills; fewer is faster).
  ContextWindow(vtkContextItem* item, int width_px, int height_px, int multisamples = 8);
  ~ContextWindow();
  ContextWindow(const ContextWindow&) = delete;
  ContextWindow& operator=(const ContextWindow&) = delete;

  /// Paints the item again (it reads its current data).
  void render();
  /// The window, rendered (for the PNG and SVG writers).
  vtkRenderWindow* window() const;
  /// What the window shows as RGB, rows from the top, into `out` (resized).
  void read_rgb(RgbImage& out) const;

 private:
  struct Parts;                   // the renderer, actor and window
  std::unique_ptr<Parts> parts_;
};

/// Writes `image` as a PNG (libpng, no row filter, zlib level `compression` 0..9 with the
/// run-length strategy). Throws kinelab::DataError when it cannot.
void write_rgb_png(const RgbImage& image, const std::filesystem::path& png_path, int compression = 6);

/// The vector formats gl2ps writes from a window: SVG, and PDF (the same vector content:
/// Context2D lines, shapes and text as PDF drawing and text operators).
enum class VectorFormat { svg, pdf };

/// Draws `item` at `width_px` x `height_px` and writes a PNG at `png_path` (painted on the CPU:
/// raster_painter.hpp) and a vector file (`format`) titled `title` at `svg_path` (an OpenGL
/// window and gl2ps), each only when its path is not empty. Throws kinelab::DataError when a
/// file cannot be written.
void render_context_item(vtkContextItem* item, int width_px, int height_px, const std::filesystem::path& png_path,
                         const std::filesystem::path& svg_path, const std::string& title,
                         VectorFormat format = VectorFormat::svg);

/// Writes what `window` shows (rendered) as a PNG (write_rgb_png). Throws kinelab::DataError
/// when it cannot.
void write_window_png(vtkRenderWindow* window, const std::filesystem::path& png_path);

/// Writes what `window` shows as an SVG (or a PDF) titled `title` with gl2ps (Context2D and
/// chart items as vectors). Throws kinelab::DataError when gl2ps writes nothing.
void write_window_svg(vtkRenderWindow* window, const std::filesystem::path& svg_path, const std::string& title,
                      VectorFormat format = VectorFormat::svg);

}  // namespace kinelab_draw
