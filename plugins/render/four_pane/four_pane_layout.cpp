#include "four_pane_layout.hpp"

#include <algorithm>

namespace kinelab_four_pane {

FourPaneLayout four_pane_layout(int width_px, int height_px) {
  FourPaneLayout l;
  l.width_px = width_px;
  l.height_px = height_px;
  const double s = std::clamp(std::min(width_px / 1600.0, height_px / 1200.0), 0.4, 2.5);
  l.font_scale = s;
  l.title_band = static_cast<int>(88 * s);
  l.legend_band = static_cast<int>(56 * s);
  const int grid_h = height_px - l.title_band - l.legend_band;
  l.separator_x = width_px / 2;
  l.separator_y = l.title_band + grid_h / 2;
  // Margins inside a cell: the pane's title above, tick labels and the y title left, tick
  // labels and the x title below, room for the last x tick label on the right.
  const int left = static_cast<int>(100 * s), right = static_cast<int>(40 * s);
  const int top = static_cast<int>(44 * s), bottom = static_cast<int>(78 * s);
  for (int k = 0; k < 4; ++k) {
    const int col = k % 2, row = k / 2;
    PixelRect cell;
    cell.x = col == 0 ? 0 : l.separator_x;
    cell.y = row == 0 ? l.title_band : l.separator_y;
    cell.width = col == 0 ? l.separator_x : width_px - l.separator_x;
    cell.height = row == 0 ? l.separator_y - l.title_band : l.title_band + grid_h - l.separator_y;
    l.cells[static_cast<std::size_t>(k)] = cell;
    l.panes[static_cast<std::size_t>(k)] = {cell.x + left, cell.y + top, std::max(1, cell.width - left - right),
                                            std::max(1, cell.height - top - bottom)};
  }
  return l;
}

}  // namespace kinelab_four_pane
