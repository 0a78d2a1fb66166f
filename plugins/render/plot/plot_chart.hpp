#pragma once
// Draws PlotData as a VTK chart (vtkChartXY in a vtkContextView, offscreen: an X server is
// needed) and writes it as PNG and, optionally, vector SVG (charts export fully as vectors
// through gl2ps; ../shared/howto/graphics-on-this-machine.md).
#include <filesystem>
#include <string>

#include "context_output.hpp"
#include "plot_data.hpp"

namespace kinelab_plot {

/// The colour of series k, "#rrggbb" (blue, red, green, purple, orange, ...).
const char* series_colour(std::size_t k);

/// Renders the chart of `data` titled `title` with `x_label`, `width_px` x `height_px`, and
/// writes a PNG at `png_path` and a vector file (`format`: SVG or PDF) at `svg_path`, each
/// only when its path is not empty.
void draw_plot(const PlotData& data, const std::string& title, const std::string& x_label, int width_px,
               int height_px, const std::filesystem::path& png_path, const std::filesystem::path& svg_path,
               kinelab_draw::VectorFormat format = kinelab_draw::VectorFormat::svg);

}  // namespace kinelab_plot
