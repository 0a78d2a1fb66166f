#pragma once
// Draws a StickFigure with VTK's Context2D API offscreen (an X server is needed: see
// x_display.hpp) and writes it as PNG and, optionally, vector SVG (gl2ps exports Context2D
// lines and text as SVG elements; ../shared/howto/graphics-on-this-machine.md).
#include <filesystem>
#include <string>

#include <kinelab/render/viewport.hpp>

#include "stick_figure.hpp"

namespace kinelab_stick {

/// Where the pane sits in the image: margins for the title, axes and legend, pixels.
struct CanvasLayout {
  int width_px = 0, height_px = 0;              ///< the whole image
  int left = 0, right = 0, top = 0, bottom = 0;  ///< margins around the pane
  double font_scale = 1.0;                       ///< 1 at 1600 x 900
  /// The pane (image minus margins).
  kinelab::render::PaneSize pane() const { return {width_px - left - right, height_px - top - bottom}; }
};

/// The layout of an image of `width_px` x `height_px`.
CanvasLayout canvas_layout(int width_px, int height_px);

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

/// The colours, "#rrggbb": a side's, and trajectory k's.
const char* side_colour(Side side);
const char* trajectory_colour(std::size_t k);

}  // namespace kinelab_stick
