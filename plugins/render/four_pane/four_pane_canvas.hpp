#pragma once
// Draws a FourPaneFigure with VTK's Context2D API and writes it as PNG (painted on the CPU)
// and, optionally, vector SVG (an OpenGL window and gl2ps: an X server is needed,
// x_display.hpp).
#include <filesystem>
#include <string>

#include "context_output.hpp"
#include "four_pane_figure.hpp"
#include "four_pane_layout.hpp"

namespace kinelab_four_pane {

/// The picture's title lines.
struct FourPaneText {
  std::string title;     ///< top line
  std::string subtitle;  ///< second line: the instant and the scale
};

/// Renders `figure` and writes a PNG at `png_path` and a vector file (`format`: SVG or PDF)
/// at `svg_path`, each only when its path is not empty. Throws kinelab::DataError when VTK
/// cannot write a file.
void draw_four_pane_picture(const FourPaneFigure& figure, const FourPaneLayout& layout, const FourPaneText& text,
                            const std::filesystem::path& png_path, const std::filesystem::path& svg_path,
                            kinelab_draw::VectorFormat format = kinelab_draw::VectorFormat::svg);

}  // namespace kinelab_four_pane
