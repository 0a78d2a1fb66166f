#include "four_pane_canvas.hpp"

#include <string>
#include <vector>

#include <vtkContext2D.h>
#include <vtkContextItem.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkTextProperty.h>

#include "context_output.hpp"
#include "context_paint.hpp"
#include "event_paint.hpp"

namespace kinelab_four_pane {

namespace {

using kinelab_draw::draw_text;
using kinelab_draw::set_font;
using kinelab_draw::set_pen;
using kinelab_draw::Side;

// The Context2D painter: the four panes, the title and the shared legend, in image pixels
// with y up.
class FourPaneItem final : public vtkContextItem {
 public:
  static FourPaneItem* New();
  vtkTypeMacro(FourPaneItem, vtkContextItem)

  const FourPaneFigure* figure = nullptr;
  const FourPaneLayout* layout = nullptr;
  const FourPaneText* text = nullptr;

  bool Paint(vtkContext2D* painter) override {
    for (std::size_t k = 0; k < 4; ++k) paint_pane(painter, figure->panes[k], layout->panes[k]);
    paint_titles(painter);
    paint_legend(painter);
    return true;
  }

 private:
  double sc(double v) const { return v * layout->font_scale; }
  // Image pixels, y down -> Context2D, y up.
  float fy(double y_down) const { return static_cast<float>(layout->height_px - y_down); }

  void paint_pane(vtkContext2D* p, const PaneFigure& pane, const PixelRect& r) const {
    const auto X = [&](double x) { return static_cast<float>(r.x + x); };
    const auto Y = [&](double y) { return fy(r.y + y); };
    const double w = r.width, h = r.height, tick = sc(8), gap = sc(8);
    for (const auto& t : pane.x_ticks) {  // grid, ticks into the pane, labels below it
      set_pen(p, "#e6e6e6", 1.0);
      p->DrawLine(X(t.px), Y(1), X(t.px), Y(h - 1));
      set_pen(p, "#000000", 1.3);
      p->DrawLine(X(t.px), Y(h), X(t.px), Y(h - tick));
      p->DrawLine(X(t.px), Y(0), X(t.px), Y(tick));
      set_font(p, sc(15), false, VTK_TEXT_CENTERED, VTK_TEXT_TOP);
      draw_text(p, X(t.px), Y(h + gap), t.label);
    }
    for (const auto& t : pane.y_ticks) {
      set_pen(p, "#e6e6e6", 1.0);
      p->DrawLine(X(1), Y(t.px), X(w - 1), Y(t.px));
      set_pen(p, "#000000", 1.3);
      p->DrawLine(X(0), Y(t.px), X(tick), Y(t.px));
      p->DrawLine(X(w), Y(t.px), X(w - tick), Y(t.px));
      set_font(p, sc(15), false, VTK_TEXT_RIGHT, VTK_TEXT_CENTERED);
      draw_text(p, X(-gap), Y(t.px), t.label);
    }
    for (std::size_t k = 0; k < pane.trajectories.size(); ++k) {  // the paths under the figure
      set_pen(p, kinelab_draw::trajectory_colour(k), sc(1.6));
      for (const auto& s : pane.trajectories[k]) p->DrawLine(X(s.a.x()), Y(s.a.y()), X(s.b.x()), Y(s.b.y()));
    }
    for (const Side side : {Side::centre, Side::left, Side::right}) {  // the sides over the grey
      set_pen(p, kinelab_draw::side_colour(side), sc(2.6));
      for (const auto& l : pane.lines)
        if (l.side == side) p->DrawLine(X(l.px.a.x()), Y(l.px.a.y()), X(l.px.b.x()), Y(l.px.b.y()));
    }
    set_pen(p, kinelab_draw::highlight_colour(), kinelab_draw::kHighlightWidthFactor * sc(2.6));  // over the sides
    for (const auto& l : pane.lines)
      if (l.highlighted) p->DrawLine(X(l.px.a.x()), Y(l.px.a.y()), X(l.px.b.x()), Y(l.px.b.y()));
    kinelab_draw::paint_event_marks(p, pane.marks, {static_cast<double>(r.x), static_cast<double>(r.y), w, h,
                                                    layout->height_px},
                                    sc(13), layout->font_scale);
    set_pen(p, "#000000", 1.3);  // the frame
    p->DrawLine(X(0), Y(0), X(w), Y(0));
    p->DrawLine(X(w), Y(0), X(w), Y(h));
    p->DrawLine(X(w), Y(h), X(0), Y(h));
    p->DrawLine(X(0), Y(h), X(0), Y(0));
    set_font(p, sc(16), false, VTK_TEXT_CENTERED, VTK_TEXT_TOP);
    draw_text(p, X(w / 2), Y(h + sc(34)), pane.x_label);
    set_font(p, sc(16), false, VTK_TEXT_CENTERED, VTK_TEXT_BOTTOM, 90);
    draw_text(p, X(-sc(62)), Y(h / 2), pane.y_label);
    set_font(p, sc(18), true, VTK_TEXT_CENTERED, VTK_TEXT_BOTTOM);
    draw_text(p, X(w / 2), Y(-sc(10)), pane.title);
  }

  void paint_titles(vtkContext2D* p) const {
    const double centre = layout->width_px / 2.0;
    set_font(p, sc(24), true, VTK_TEXT_CENTERED, VTK_TEXT_TOP);
    draw_text(p, centre, fy(sc(14)), text->title);
    set_font(p, sc(16), false, VTK_TEXT_CENTERED, VTK_TEXT_TOP);
    draw_text(p, centre, fy(sc(50)), text->subtitle);
  }

  // One legend for all panes in the bottom band: the sides, then the paths and the
  // highlighted links when there are any.
  void paint_legend(vtkContext2D* p) const {
    const double w = sc(2.6);
    struct Entry {
      const char* colour;
      double width;
      std::string label;
    };
    std::vector<Entry> entries{{kinelab_draw::side_colour(Side::left), w, "left side"},
                               {kinelab_draw::side_colour(Side::right), w, "right side"},
                               {kinelab_draw::side_colour(Side::centre), w, "head, shoulders, hips"}};
    if (!figure->trajectory_legend.empty())
      entries.push_back({kinelab_draw::trajectory_colour(0), sc(1.6), figure->trajectory_legend});
    if (!figure->highlight_legend.empty())
      entries.push_back({kinelab_draw::highlight_colour(), kinelab_draw::kHighlightWidthFactor * w,
                         figure->highlight_legend});
    const double y = fy(layout->height_px - layout->legend_band / 2.0);
    if (entries.size() == 3) {  // the sides alone: centred, 260 px apart at 1600 px
      double x = layout->width_px / 2.0 - 1.5 * sc(260) + sc(20);
      for (const auto& e : entries) {
        kinelab_draw::legend_entry(p, x, y, sc(36), e.colour, e.width, e.label, sc(16));
        x += sc(260);
      }
      return;
    }
    // More entries: from the left edge, 250 px apart, the last (the longest, the links' names)
    // keeping the rest of the band.
    double x = sc(40);
    for (const auto& e : entries) {
      kinelab_draw::legend_entry(p, x, y, sc(36), e.colour, e.width, e.label, sc(16));
      x += sc(250);
    }
  }
};

vtkStandardNewMacro(FourPaneItem);

}  // namespace

void draw_four_pane_picture(const FourPaneFigure& figure, const FourPaneLayout& layout, const FourPaneText& text,
                            const std::filesystem::path& png_path, const std::filesystem::path& svg_path,
                            kinelab_draw::VectorFormat format) {
  vtkNew<FourPaneItem> item;
  item->figure = &figure;
  item->layout = &layout;
  item->text = &text;
  kinelab_draw::render_context_item(item, layout.width_px, layout.height_px, png_path, svg_path, text.title, format);
}

}  // namespace kinelab_four_pane
