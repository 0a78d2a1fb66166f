#include "stick_canvas.hpp"

#include <algorithm>

#include <vtkContext2D.h>
#include <vtkContextItem.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkTextProperty.h>

#include <kinelab/error.hpp>

#include "context_output.hpp"
#include "context_paint.hpp"
#include "event_paint.hpp"
#include "raster_painter.hpp"

namespace kinelab_draw {

namespace {


// The Context2D painter: every line, marker and text of the picture, in image pixels with y up.
class StickItem final : public vtkContextItem {
 public:
  static StickItem* New();
  vtkTypeMacro(StickItem, vtkContextItem)

  const StickPicture* figure = nullptr;
  const CanvasLayout* layout = nullptr;
  const CanvasText* text = nullptr;

  bool Paint(vtkContext2D* painter) override {
    paint_frame(painter);
    paint_axes(painter);
    for (std::size_t k = 0; k < figure->trajectories.size(); ++k) {
      pen(painter, trajectory_colour(k), 1.6);
      for (const auto& s : figure->trajectories[k]) line(painter, s);
    }
    // Centre links first, then left and right, so the sides are not hidden by grey lines.
    for (const Side side : {Side::centre, Side::left, Side::right}) {
      pen(painter, side_colour(side), 2.2 * layout->font_scale);
      for (const auto& l : figure->links)
        if (l.side == side) line(painter, l.px);
    }
    pen(painter, highlight_colour(), kHighlightWidthFactor * 2.2 * layout->font_scale);  // over the sides
    for (const auto& l : figure->links)
      if (l.highlighted) line(painter, l.px);
    paint_event_marks(painter, figure->marks, {static_cast<double>(layout->left), static_cast<double>(layout->top),
                                               static_cast<double>(figure->pane.width_px),
                                               static_cast<double>(figure->pane.height_px), layout->height_px},
                      15 * layout->font_scale, layout->font_scale);
    paint_titles(painter);
    paint_legend(painter);
    return true;
  }

 private:
  // Pane pixels (y down) -> image pixels (y up).
  float ix(double x) const { return static_cast<float>(layout->left + x); }
  float iy(double y) const { return static_cast<float>(layout->height_px - layout->top - y); }

  void pen(vtkContext2D* p, const char* colour, double width) const { set_pen(p, colour, width); }
  void line(vtkContext2D* p, const kinelab::render::Segment2& s) const {
    p->DrawLine(ix(s.a.x()), iy(s.a.y()), ix(s.b.x()), iy(s.b.y()));
  }
  void font(vtkContext2D* p, double size_pt, bool bold, int h_just, int v_just, double angle_deg = 0) const {
    set_font(p, size_pt * layout->font_scale, bold, h_just, v_just, angle_deg);
  }

  void paint_frame(vtkContext2D* p) const {
    const auto pane = figure->pane;
    pen(p, "#000000", 1.5);
    p->DrawLine(ix(0), iy(0), ix(pane.width_px), iy(0));
    p->DrawLine(ix(pane.width_px), iy(0), ix(pane.width_px), iy(pane.height_px));
    p->DrawLine(ix(pane.width_px), iy(pane.height_px), ix(0), iy(pane.height_px));
    p->DrawLine(ix(0), iy(pane.height_px), ix(0), iy(0));
  }

  // Ticks point into the pane (nothing but the labels lies outside it), light grid lines.
  void paint_axes(vtkContext2D* p) const {
    const auto pane = figure->pane;
    const double tick = 10 * layout->font_scale, gap = 12 * layout->font_scale;
    for (const auto& t : figure->x_ticks) {
      pen(p, "#e6e6e6", 1.0);
      p->DrawLine(ix(t.px), iy(1), ix(t.px), iy(pane.height_px - 1));
      pen(p, "#000000", 1.5);
      p->DrawLine(ix(t.px), iy(pane.height_px), ix(t.px), iy(pane.height_px - tick));
      p->DrawLine(ix(t.px), iy(0), ix(t.px), iy(tick));
      font(p, 17, false, VTK_TEXT_CENTERED, VTK_TEXT_TOP);
      draw_text(p, ix(t.px), iy(pane.height_px + gap), t.label);
    }
    for (const auto& t : figure->y_ticks) {
      pen(p, "#e6e6e6", 1.0);
      p->DrawLine(ix(1), iy(t.px), ix(pane.width_px - 1), iy(t.px));
      pen(p, "#000000", 1.5);
      p->DrawLine(ix(0), iy(t.px), ix(tick), iy(t.px));
      p->DrawLine(ix(pane.width_px), iy(t.px), ix(pane.width_px - tick), iy(t.px));
      font(p, 17, false, VTK_TEXT_RIGHT, VTK_TEXT_CENTERED);
      draw_text(p, ix(-gap), iy(t.px), t.label);
    }
    font(p, 19, false, VTK_TEXT_CENTERED, VTK_TEXT_TOP);
    draw_text(p, ix(pane.width_px / 2.0), iy(pane.height_px + 45 * layout->font_scale), figure->x_label);
    font(p, 19, false, VTK_TEXT_CENTERED, VTK_TEXT_BOTTOM, 90);
    draw_text(p, ix(-75 * layout->font_scale), iy(pane.height_px / 2.0), figure->y_label);
  }

  void paint_titles(vtkContext2D* p) const {
    const double centre = layout->left + figure->pane.width_px / 2.0;
    font(p, 24, true, VTK_TEXT_CENTERED, VTK_TEXT_TOP);
    draw_text(p, static_cast<float>(centre), static_cast<float>(layout->height_px - 14 * layout->font_scale),
                  text->title);
    font(p, 17, false, VTK_TEXT_CENTERED, VTK_TEXT_TOP);
    draw_text(p, static_cast<float>(centre), static_cast<float>(layout->height_px - 48 * layout->font_scale),
                  text->subtitle);
  }

  void legend_entry(vtkContext2D* p, double y, const char* colour, double width, const std::string& label) const {
    ::kinelab_draw::legend_entry(p, layout->width_px - layout->right + 24 * layout->font_scale, y,
                               36 * layout->font_scale, colour, width, label, 17 * layout->font_scale);
  }

  void paint_legend(vtkContext2D* p) const {
    double y = layout->height_px - layout->top - 20 * layout->font_scale;
    const double step = 30 * layout->font_scale, w = 2.2 * layout->font_scale;
    legend_entry(p, y, side_colour(Side::left), w, "left side");
    legend_entry(p, y -= step, side_colour(Side::right), w, "right side");
    legend_entry(p, y -= step, side_colour(Side::centre), w, "head, shoulders, hips");
    for (std::size_t k = 0; k < text->trajectory_names.size(); ++k)
      legend_entry(p, y -= step, trajectory_colour(k), 1.6, "path of " + text->trajectory_names[k]);
    for (const auto& name : figure->highlighted)
      legend_entry(p, y -= step, highlight_colour(), kHighlightWidthFactor * w, name);
  }
};

vtkStandardNewMacro(StickItem);

}  // namespace

struct StickCanvas::Parts {
  vtkNew<StickItem> item;
  std::unique_ptr<RasterPainter> raster;   // PNG and RGB: drawn on the CPU
  std::unique_ptr<ContextWindow> window;   // SVG: VTK's OpenGL window and gl2ps, made when first asked for
  CanvasLayout layout;
  std::string title;
};

StickCanvas::StickCanvas(const CanvasLayout& layout, int multisamples) : parts_(std::make_unique<Parts>()) {
  parts_->layout = layout;
  parts_->item->layout = &parts_->layout;
  parts_->raster = std::make_unique<RasterPainter>(parts_->item, layout.width_px, layout.height_px, multisamples > 0);
}

StickCanvas::~StickCanvas() = default;

void StickCanvas::draw(const StickPicture& picture, const CanvasText& text) {
  parts_->item->figure = &picture;
  parts_->item->text = &text;
  parts_->title = text.title;
  parts_->raster->render();
}

void StickCanvas::write_png(const std::filesystem::path& png_path) const { write_rgb_png(parts_->raster->image(), png_path); }

void StickCanvas::write_svg(const std::filesystem::path& svg_path, VectorFormat format) const {
  if (!parts_->window)
    parts_->window = std::make_unique<ContextWindow>(parts_->item, parts_->layout.width_px, parts_->layout.height_px);
  parts_->window->render();
  write_window_svg(parts_->window->window(), svg_path, parts_->title, format);
}

void StickCanvas::read_rgb(RgbImage& out) const { out = parts_->raster->image(); }

const RgbImage& StickCanvas::image() const { return parts_->raster->image(); }

vtkSmartPointer<vtkContextItem> stick_item(const StickPicture* picture, const CanvasLayout* layout,
                                           const CanvasText* text) {
  auto item = vtkSmartPointer<StickItem>::New();
  item->figure = picture;
  item->layout = layout;
  item->text = text;
  return item;
}

void draw_stick_picture(const StickPicture& picture, const CanvasLayout& layout, const CanvasText& text,
                        const std::filesystem::path& png_path, const std::filesystem::path& svg_path,
                        VectorFormat format) {
  StickCanvas canvas(layout);
  canvas.draw(picture, text);
  if (!png_path.empty()) canvas.write_png(png_path);
  if (!svg_path.empty()) canvas.write_svg(svg_path, format);
}

}  // namespace kinelab_draw
