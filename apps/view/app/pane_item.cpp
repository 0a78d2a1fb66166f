#include "pane_item.hpp"

#include <algorithm>

#include <vtkBrush.h>
#include <vtkContext2D.h>
#include <vtkObjectFactory.h>
#include <vtkPen.h>

namespace kinelab_view {

vtkStandardNewMacro(PaneItem);

PaneItem::PaneItem() : stick_(kinelab_draw::stick_item(&content.picture, &layout_, &text_)) {}
PaneItem::~PaneItem() = default;

void PaneItem::set_size(int width_px, int height_px) {
  layout_ = {};
  layout_.width_px = width_px;
  layout_.height_px = height_px;
  // render.stick's text and line widths are sized for 1600 x 900 (scale 1); a pane is a
  // fraction of that, but its links must stay as easy to see (at least 0.75: 1.65 px lines,
  // an 18 px title).
  layout_.font_scale = std::clamp(std::min(width_px / 1600.0, height_px / 900.0) * 1.6, 0.75, 1.0);
}

bool PaneItem::Paint(vtkContext2D* p) {
  text_.title = label;
  stick_->Paint(p);
  p->GetPen()->SetLineType(vtkPen::NO_PEN);
  p->GetBrush()->SetColor(40, 40, 40);
  const float h = static_cast<float>(layout_.height_px);
  for (const auto& px : content.landmarks)  // pane pixels (y down) -> the item's (y up)
    p->DrawEllipse(static_cast<float>(px.x()), h - static_cast<float>(px.y()), 2.5f, 2.5f);
  return true;
}

}  // namespace kinelab_view
