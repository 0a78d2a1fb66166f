#include "overlay_item.hpp"

#include <vtkBrush.h>
#include <vtkContext2D.h>
#include <vtkObjectFactory.h>
#include <vtkPen.h>

namespace kinelab_digitize {

vtkStandardNewMacro(OverlayItem);

bool OverlayItem::Paint(vtkContext2D* p) {
  // Widget pixels (y down) -> the item's (y up). The device draws a point half a pixel down
  // and left of where it is given (as VTK's OpenGL device does, raster_device_2d.cpp): the
  // + 0.5 puts it where the widget point is.
  const auto x = [](double wx) { return static_cast<float>(wx + 0.5); };
  const auto y = [this](double wy) { return static_cast<float>(height_px - wy + 0.5); };
  vtkPen* pen = p->GetPen();
  vtkBrush* brush = p->GetBrush();
  const auto draw_lines = [&](const std::vector<OverlayLine>& list) {
    pen->SetLineType(vtkPen::SOLID_LINE);
    for (const auto& l : list) {
      pen->SetColor(l.colour[0], l.colour[1], l.colour[2], 255);
      pen->SetWidth(static_cast<float>(l.width_px));
      p->DrawLine(x(l.a.x()), y(l.a.y()), x(l.b.x()), y(l.b.y()));
    }
  };
  draw_lines(lines);
  for (const auto& d : discs) {
    if (d.fill) brush->SetColor((*d.fill)[0], (*d.fill)[1], (*d.fill)[2], 255);
    else brush->SetOpacity(0);
    pen->SetColor(d.outline[0], d.outline[1], d.outline[2], 255);
    pen->SetWidth(static_cast<float>(d.outline_px));
    const float r = static_cast<float>(d.radius_px);
    p->DrawEllipticArc(x(d.centre.x()), y(d.centre.y()), r, r, 0, 360);
  }
  draw_lines(marks);
  return true;
}

}  // namespace kinelab_digitize
