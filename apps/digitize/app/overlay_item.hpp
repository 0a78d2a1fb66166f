#pragma once
// The digitizer's overlay as a Context2D item, painted over the camera picture by the
// pipeline's CPU device (RasterDevice2D, plugins/render/common), as the viewer's panes and
// the render plugins' pictures are: lines already clipped to the view (the SDK's region-code
// clipping), discs with an outline, all in widget pixels (y down, pixel centres at + 0.5).
#include <array>
#include <optional>
#include <vector>

#include <vtkContextItem.h>

#include <Eigen/Core>

namespace kinelab_digitize {

using Rgb = std::array<unsigned char, 3>;

struct OverlayLine {
  Eigen::Vector2d a, b;  ///< widget pixels, inside the view
  Rgb colour{};
  double width_px = 1;
};

struct OverlayDisc {
  Eigen::Vector2d centre;       ///< widget pixels
  double radius_px = 1;
  std::optional<Rgb> fill;      ///< none: the outline only
  Rgb outline{};
  double outline_px = 1;
};

class OverlayItem final : public vtkContextItem {
 public:
  static OverlayItem* New();
  vtkTypeMacro(OverlayItem, vtkContextItem)

  int height_px = 0;                ///< the view's height (the item's y runs up)
  std::vector<OverlayLine> lines;   ///< drawn first, in order
  std::vector<OverlayDisc> discs;   ///< then these, in order
  std::vector<OverlayLine> marks;   ///< last, over the discs (the prediction's cross)

  bool Paint(vtkContext2D* painter) override;

 protected:
  OverlayItem() = default;
  ~OverlayItem() override = default;
};

}  // namespace kinelab_digitize
