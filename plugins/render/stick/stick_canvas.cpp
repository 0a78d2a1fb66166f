#include "stick_canvas.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <system_error>

#include <vtkBrush.h>
#include <vtkContext2D.h>
#include <vtkContextActor.h>
#include <vtkContextItem.h>
#include <vtkContextScene.h>
#include <vtkGL2PSExporter.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPNGWriter.h>
#include <vtkPen.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <kinelab/error.hpp>

namespace kinelab_stick {

namespace {

constexpr const char* font_regular = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr const char* font_bold = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

std::array<unsigned char, 3> rgb(const char* hex) {
  const unsigned long v = std::strtoul(hex + 1, nullptr, 16);
  return {static_cast<unsigned char>(v >> 16), static_cast<unsigned char>(v >> 8), static_cast<unsigned char>(v)};
}

void draw_text(vtkContext2D* p, float x, float y, const std::string& s) { p->DrawString(x, y, vtkStdString(s)); }

// The Context2D painter: every line and text of the picture, in image pixels with y up.
class StickItem final : public vtkContextItem {
 public:
  static StickItem* New();
  vtkTypeMacro(StickItem, vtkContextItem)

  const StickFigure* figure = nullptr;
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
    paint_titles(painter);
    paint_legend(painter);
    return true;
  }

 private:
  // Pane pixels (y down) -> image pixels (y up).
  float ix(double x) const { return static_cast<float>(layout->left + x); }
  float iy(double y) const { return static_cast<float>(layout->height_px - layout->top - y); }

  void pen(vtkContext2D* p, const char* colour, double width) const {
    const auto c = rgb(colour);
    p->GetPen()->SetColor(c[0], c[1], c[2]);
    p->GetPen()->SetWidth(static_cast<float>(std::max(1.0, width)));
    p->GetPen()->SetLineType(vtkPen::SOLID_LINE);
  }
  void line(vtkContext2D* p, const kinelab::render::Segment2& s) const {
    p->DrawLine(ix(s.a.x()), iy(s.a.y()), ix(s.b.x()), iy(s.b.y()));
  }
  void font(vtkContext2D* p, double size_pt, bool bold, int h_just, int v_just, double angle_deg = 0) const {
    vtkTextProperty* t = p->GetTextProp();
    t->SetFontFamily(VTK_FONT_FILE);
    t->SetFontFile(bold ? font_bold : font_regular);
    t->SetFontSize(static_cast<int>(size_pt * layout->font_scale + 0.5));
    t->SetColor(0.1, 0.1, 0.1);
    t->SetBold(false);
    t->SetOrientation(angle_deg);
    t->SetJustification(h_just);
    t->SetVerticalJustification(v_just);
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
    const double x = layout->width_px - layout->right + 24 * layout->font_scale;
    pen(p, colour, width);
    p->DrawLine(static_cast<float>(x), static_cast<float>(y), static_cast<float>(x + 36 * layout->font_scale),
                static_cast<float>(y));
    font(p, 17, false, VTK_TEXT_LEFT, VTK_TEXT_CENTERED);
    draw_text(p, static_cast<float>(x + 46 * layout->font_scale), static_cast<float>(y), label);
  }

  void paint_legend(vtkContext2D* p) const {
    double y = layout->height_px - layout->top - 20 * layout->font_scale;
    const double step = 30 * layout->font_scale, w = 2.2 * layout->font_scale;
    legend_entry(p, y, side_colour(Side::left), w, "left side");
    legend_entry(p, y -= step, side_colour(Side::right), w, "right side");
    legend_entry(p, y -= step, side_colour(Side::centre), w, "head, shoulders, hips");
    for (std::size_t k = 0; k < text->trajectory_names.size(); ++k)
      legend_entry(p, y -= step, trajectory_colour(k), 1.6, "path of " + text->trajectory_names[k]);
  }
};

vtkStandardNewMacro(StickItem);

void write_png(vtkRenderWindow* window, const std::filesystem::path& png_path) {
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->SetInputBufferTypeToRGB();
  grab->Update();
  vtkNew<vtkPNGWriter> png;
  png->SetFileName(png_path.c_str());
  png->SetInputConnection(grab->GetOutputPort());
  png->Write();
  if (png->GetErrorCode() != 0 || !std::filesystem::exists(png_path))
    throw kinelab::DataError("VTK could not write the PNG " + png_path.string());
}

// gl2ps writes <prefix>.svg: export beside the target, then move it there.
void write_svg(vtkRenderWindow* window, const std::filesystem::path& svg_path, const std::string& title) {
  const std::filesystem::path prefix = svg_path.string() + ".gl2ps";
  vtkNew<vtkGL2PSExporter> svg;
  svg->SetRenderWindow(window);
  svg->SetFileFormatToSVG();
  svg->SetFilePrefix(prefix.c_str());
  svg->CompressOff();
  svg->TextAsPathOff();
  svg->SetTitle(title.c_str());
  svg->Write();
  std::error_code ec;
  std::filesystem::rename(prefix.string() + ".svg", svg_path, ec);
  if (ec) throw kinelab::DataError("VTK's gl2ps exporter wrote no SVG for " + svg_path.string() + ": " + ec.message());
}

}  // namespace

const char* side_colour(Side side) {
  switch (side) {
    case Side::left: return "#1f77b4";   // blue
    case Side::right: return "#d62728";  // red
    default: return "#7f7f7f";           // grey
  }
}

const char* trajectory_colour(std::size_t k) {
  static constexpr std::array<const char*, 5> colours{"#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2"};
  return colours[k % colours.size()];
}

void draw_stick_picture(const StickFigure& figure, const CanvasLayout& layout, const CanvasText& text,
                        const std::filesystem::path& png_path, const std::filesystem::path& svg_path) {
  vtkNew<StickItem> item;
  item->figure = &figure;
  item->layout = &layout;
  item->text = &text;
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkContextActor> actor;
  actor->GetScene()->AddItem(item);
  actor->GetScene()->SetRenderer(renderer);
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(8);
  window->SetSize(layout.width_px, layout.height_px);
  window->AddRenderer(renderer);
  window->Render();

  if (!png_path.empty()) write_png(window, png_path);
  if (!svg_path.empty()) write_svg(window, svg_path, text.title);
}

}  // namespace kinelab_stick
