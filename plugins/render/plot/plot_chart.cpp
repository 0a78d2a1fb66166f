#include "plot_chart.hpp"

#include <algorithm>
#include <array>

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContext2D.h>
#include <vtkContextItem.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderWindow.h>
#include <vtkRect.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <kinelab/number_text.hpp>

#include "context_output.hpp"
#include "context_paint.hpp"
#include "event_paint.hpp"
#include "label_stacking.hpp"

namespace kinelab_plot {

namespace {

// An event label's colour: its foot's side (left blue, right red), dark grey when it has none.
const char* event_colour(kinelab_draw::Side side) {
  return side == kinelab_draw::Side::centre ? "#4d4d4d" : kinelab_draw::side_colour(side);
}

// The event labels at the foot of their lines, in their lines' colours, placed in scene
// pixels once the chart has been laid out (the first render): stacked upwards where
// neighbours would overlap (label_stacking.hpp; eight contacts in 1.2 s are 0.08 s apart).
class EventLabels final : public vtkContextItem {
 public:
  static EventLabels* New();
  vtkTypeMacro(EventLabels, vtkContextItem)

  struct Label {
    float x = 0;  ///< the line's scene x
    std::string text;
    kinelab_draw::Side side = kinelab_draw::Side::centre;
  };
  std::vector<Label> labels;
  double font_px = 14;
  float left = 0, right = 0, bottom = 0, top = 0;  ///< the plot area, scene pixels (y up)

  bool Paint(vtkContext2D* p) override {
    // Stacking works in y-down pixels measured from the plot area's top.
    std::vector<Eigen::Vector2d> anchors, sizes;
    kinelab_draw::set_font(p, font_px, false, VTK_TEXT_LEFT, VTK_TEXT_BOTTOM);
    for (const auto& l : labels) {
      float b[4];
      p->ComputeStringBounds(l.text.c_str(), b);
      anchors.emplace_back(l.x, top - bottom);
      sizes.emplace_back(b[2], b[3]);
    }
    const auto boxes = kinelab_draw::stack_labels(anchors, sizes, 4, {left, 0, right, top - bottom});
    for (std::size_t k = 0; k < labels.size(); ++k) {
      kinelab_draw::set_font(p, font_px, false, VTK_TEXT_LEFT, VTK_TEXT_BOTTOM);
      kinelab_draw::set_text_colour(p, event_colour(labels[k].side));
      kinelab_draw::draw_text(p, boxes[k].x0, top - boxes[k].y1, labels[k].text);
    }
    return true;
  }
};

vtkStandardNewMacro(EventLabels);

vtkSmartPointer<vtkTable> xy_table(const std::vector<std::pair<double, double>>& points, const std::string& name) {
  vtkNew<vtkDoubleArray> t, v;
  t->SetName("time_s");
  v->SetName(name.c_str());
  for (const auto& [x, y] : points) {
    t->InsertNextValue(x);
    v->InsertNextValue(y);
  }
  auto table = vtkSmartPointer<vtkTable>::New();
  table->AddColumn(t);
  table->AddColumn(v);
  return table;
}

void add_line(vtkChartXY* chart, vtkTable* table, const char* colour, double width, bool in_legend,
              const std::string& label, int line_type) {
  vtkPlot* plot = chart->AddPlot(vtkChart::LINE);
  plot->SetInputData(table, 0, 1);
  const auto c = kinelab_draw::rgb(colour);
  plot->SetColor(c[0], c[1], c[2], 255);
  plot->SetWidth(static_cast<float>(width));
  plot->GetPen()->SetLineType(line_type);
  plot->SetLabel(label);
  plot->SetLegendVisibility(in_legend);
}

void style_axis(vtkAxis* axis, const std::string& title, double lo, double hi, double s) {
  axis->SetTitle(title);
  axis->SetBehavior(vtkAxis::FIXED);
  axis->SetRange(lo, hi);
  kinelab_draw::use_font(axis->GetTitleProperties(), 17 * s, false);
  kinelab_draw::use_font(axis->GetLabelProperties(), 15 * s, false);
  axis->GetGridPen()->SetColor(225, 225, 225);
  axis->GetPen()->SetColor(0, 0, 0);
  axis->GetPen()->SetWidth(1.3f);
}

// Scene pixel of value v on `axis` (linear between its end points).
float to_scene(vtkAxis* axis, double v, int coord) {
  const float* a = axis->GetPoint1();
  const float* b = axis->GetPoint2();
  const double f = (v - axis->GetMinimum()) / (axis->GetMaximum() - axis->GetMinimum());
  return static_cast<float>(a[coord] + f * (b[coord] - a[coord]));
}

}  // namespace

const char* series_colour(std::size_t k) {
  static constexpr std::array<const char*, 6> colours{"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
  return colours[k % colours.size()];
}

void draw_plot(const PlotData& data, const std::string& title, const std::string& x_label, int width_px,
               int height_px, const std::filesystem::path& png_path, const std::filesystem::path& svg_path,
               kinelab_draw::VectorFormat format) {
  const double s = std::clamp(std::min(width_px / 1200.0, height_px / 700.0), 0.5, 2.5);
  vtkNew<vtkContextView> view;
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetMultiSamples(8);
  view->GetRenderWindow()->SetSize(width_px, height_px);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  // A white margin around the chart (its title, axes and labels inside the rectangle).
  chart->SetAutoSize(false);
  chart->SetLayoutStrategy(vtkChart::FILL_RECT);
  chart->SetSize(vtkRectf(static_cast<float>(24 * s), static_cast<float>(16 * s), static_cast<float>(width_px - 60 * s),
                          static_cast<float>(height_px - 40 * s)));
  chart->SetTitle(title);
  kinelab_draw::use_font(chart->GetTitleProperties(), 22 * s, true);
  style_axis(chart->GetAxis(vtkAxis::BOTTOM), x_label, data.from_s, data.to_s, s);
  style_axis(chart->GetAxis(vtkAxis::LEFT), data.y_label, data.y_lo, data.y_hi, s);
  chart->SetShowLegend(true);
  kinelab_draw::use_font(chart->GetLegend()->GetLabelProperties(), 15 * s, false);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::CENTER);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);

  std::vector<vtkSmartPointer<vtkTable>> tables;  // the plots keep pointers to their tables
  for (std::size_t k = 0; k < data.lines.size(); ++k) {
    const auto& line = data.lines[k];
    bool first = true;
    for (const auto& run : line.runs) {
      tables.push_back(xy_table(run, line.name));
      add_line(chart, tables.back(), series_colour(k), 2.4 * s, first,
               line.name + (line.unit.empty() ? "" : " (" + line.unit + ")"), vtkPen::SOLID_LINE);
      first = false;
    }
  }
  for (const auto& m : data.markers) {
    tables.push_back(xy_table({{m.time_s, data.y_lo}, {m.time_s, data.y_hi}}, m.name));
    // The line in a tint of the side's colour: a series may be drawn in the full colour.
    add_line(chart, tables.back(), kinelab_draw::side_tint(m.side), 1.8 * s, false, m.name, vtkPen::DASH_LINE);
  }
  view->GetRenderWindow()->Render();  // lays the chart out: the axes' end points are known now

  vtkNew<EventLabels> labels;
  labels->font_px = 14 * s;
  vtkAxis* x_axis = chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* y_axis = chart->GetAxis(vtkAxis::LEFT);
  // Near the bottom (the legend is at the top).
  labels->left = x_axis->GetPoint1()[0];
  labels->right = x_axis->GetPoint2()[0];
  labels->bottom = to_scene(y_axis, data.y_lo, 1);
  labels->top = to_scene(y_axis, data.y_hi, 1);
  for (const auto& m : data.markers)
    labels->labels.push_back({to_scene(x_axis, m.time_s, 0), kinelab_draw::event_label(m), m.side});
  view->GetScene()->AddItem(labels);
  view->GetRenderWindow()->Render();
  if (!png_path.empty()) kinelab_draw::write_window_png(view->GetRenderWindow(), png_path);
  if (!svg_path.empty()) kinelab_draw::write_window_svg(view->GetRenderWindow(), svg_path, title, format);
}

}  // namespace kinelab_plot
