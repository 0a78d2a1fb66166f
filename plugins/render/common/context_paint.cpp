#include "context_paint.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>

#include <vtkContext2D.h>
#include <vtkPen.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>

namespace kinelab_draw {

namespace {

constexpr const char* font_regular = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr const char* font_bold = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

}  // namespace

std::array<unsigned char, 3> rgb(const char* hex) {
  const unsigned long v = std::strtoul(hex + 1, nullptr, 16);
  return {static_cast<unsigned char>(v >> 16), static_cast<unsigned char>(v >> 8), static_cast<unsigned char>(v)};
}

void set_pen(vtkContext2D* p, const char* hex, double width) {
  const auto c = rgb(hex);
  p->GetPen()->SetColor(c[0], c[1], c[2]);
  p->GetPen()->SetWidth(static_cast<float>(std::max(1.0, width)));
  p->GetPen()->SetLineType(vtkPen::SOLID_LINE);
}

void use_font(vtkTextProperty* t, double size_px, bool bold) {
  t->SetFontFamily(VTK_FONT_FILE);
  t->SetFontFile(bold ? font_bold : font_regular);
  t->SetFontSize(static_cast<int>(size_px + 0.5));
  t->SetColor(0.1, 0.1, 0.1);
  t->SetBold(false);
}

void set_font(vtkContext2D* p, double size_px, bool bold, int h_just, int v_just, double angle_deg) {
  vtkTextProperty* t = p->GetTextProp();
  use_font(t, size_px, bold);
  t->SetOrientation(angle_deg);
  t->SetJustification(h_just);
  t->SetVerticalJustification(v_just);
}

void draw_text(vtkContext2D* p, double x, double y, const std::string& s) {
  p->DrawString(static_cast<float>(x), static_cast<float>(y), vtkStdString(s));
}

void legend_entry(vtkContext2D* p, double x, double y, double line_px, const char* colour, double width,
                  const std::string& label, double font_px) {
  set_pen(p, colour, width);
  p->DrawLine(static_cast<float>(x), static_cast<float>(y), static_cast<float>(x + line_px), static_cast<float>(y));
  set_font(p, font_px, false, VTK_TEXT_LEFT, VTK_TEXT_CENTERED);
  draw_text(p, x + line_px + 10 * font_px / 17, y, label);
}

}  // namespace kinelab_draw
