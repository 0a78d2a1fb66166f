#pragma once
// Where the four panes sit in render.four_pane's image: a title band on top, a legend band at
// the bottom and a 2 x 2 grid of cells between, each cell holding its pane with margins for
// the pane's title, tick labels and axis titles. Nothing is drawn on a cell's border (the
// tests check the separator column and row are background).
#include <array>

#include <kinelab/render/viewport.hpp>

namespace kinelab_four_pane {

/// A rectangle of the image, pixels, y down from the image's top.
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
  kinelab::render::PaneSize size() const { return {width, height}; }
};

/// The image's layout. Panes: 0 sagittal (top left), 1 frontal (top right), 2 transverse
/// (bottom left), 3 the free view (bottom right).
struct FourPaneLayout {
  int width_px = 0, height_px = 0;  ///< the whole image
  double font_scale = 1.0;          ///< 1 at 1600 x 1200
  int title_band = 0;               ///< height of the title band at the top
  int legend_band = 0;              ///< height of the legend band at the bottom
  std::array<PixelRect, 4> cells;   ///< the grid's cells
  std::array<PixelRect, 4> panes;   ///< the drawing region inside each cell
  int separator_x = 0;              ///< the column between the left and right cells
  int separator_y = 0;              ///< the row between the top and bottom cells
};

/// The layout of an image of `width_px` x `height_px`.
FourPaneLayout four_pane_layout(int width_px, int height_px);

}  // namespace kinelab_four_pane
