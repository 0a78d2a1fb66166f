#pragma once
// Painting helpers for VTK's Context2D painter (vector in SVG through gl2ps): pens from
// "#rrggbb", DejaVu fonts (VTK's own draws [ ] as ( ), see the graphics howto), text, and the
// body-side legend entries the stick pictures share.
#include <array>
#include <string>

class vtkContext2D;
class vtkTextProperty;

namespace kinelab_draw {

/// "#rrggbb" as red, green, blue.
std::array<unsigned char, 3> rgb(const char* hex);

/// Sets the painter's pen: colour "#rrggbb", width in pixels (at least 1), solid.
void set_pen(vtkContext2D* p, const char* hex, double width);

/// Sets `t` to DejaVu Sans (bold or regular) at `size_px`, near-black (for chart titles,
/// axes and legends as well as the painter's text).
void use_font(vtkTextProperty* t, double size_px, bool bold);

/// Sets the painter's text: DejaVu Sans (bold or regular) at `size_px`, near-black, with VTK's
/// justifications (VTK_TEXT_LEFT/CENTERED/RIGHT, VTK_TEXT_BOTTOM/CENTERED/TOP).
void set_font(vtkContext2D* p, double size_px, bool bold, int h_just, int v_just, double angle_deg = 0);

/// Draws `s` at (x, y), image pixels with y up.
void draw_text(vtkContext2D* p, double x, double y, const std::string& s);

/// A legend entry: a line `line_px` long of `colour` and `width` from (x, y), the label after
/// it, in `font_px` text.
void legend_entry(vtkContext2D* p, double x, double y, double line_px, const char* colour, double width,
                  const std::string& label, double font_px);

}  // namespace kinelab_draw
