#pragma once
// Draws a StickFigure with VTK's Context2D API offscreen (an X server is needed: see
// x_display.hpp) and writes it as PNG and, optionally, vector SVG (gl2ps exports Context2D
// lines and text as SVG elements; ../shared/howto/graphics-on-this-machine.md).
#include <filesystem>
#include <string>

#include <kinelab/render/viewport.hpp>

#include "canvas_layout.hpp"
#include "stick_figure.hpp"

namespace kinelab_stick {

/// What the picture says besides its lines.
struct CanvasText {
  std::string title;     ///< top line
  std::string subtitle;  ///< second line: window and interval
  std::vector<std::string> trajectory_names;  ///< legend entries for the paths
};

/// Renders `figure` and writes a PNG at `png_path` and an SVG at `svg_path`, each only when
/// its path is not empty. Throws kinelab::DataError when VTK cannot write a file.
void draw_stick_picture(const StickFigure& figure, const CanvasLayout& layout, const CanvasText& text,
                        const std::filesystem::path& png_path, const std::filesystem::path& svg_path);

using kinelab_draw::side_colour;
using kinelab_draw::trajectory_colour;

}  // namespace kinelab_stick
