// Viewer benchmark (issue 13: "at least 60 frames per second with 50 landmarks"): a synthetic
// trial of 50 landmarks joined by 49 links, 300 frames, drawn frame after frame at 800 x 600
// in the free view, each drawing read back into memory so every side ends with the picture:
//   - surface: the viewer's pane as shipped, VTK's Qt widget (QVTKOpenGLNativeWidget) showing
//     render.stick's Context2D item painted by the pipeline's CPU device (RasterDevice2D),
//     one texture upload and one framebuffer blit a frame (design b), grabbed with
//     grabFramebuffer; and the whole window in four-pane mode, grabbed;
//   - cpu paint: the CPU device's part of that alone (content + RasterPainter, no OpenGL);
//   - peer, OpenGL Context2D: the same item (PaneItem) in a vtkContextActor in the same kind
//     of widget, VTK's OpenGL Context2D device, no multisampling (design a), grabbed alike;
//   - peer, QPainter: the viewer's former pane (QPainter through the same Viewport into a
//     QImage), kept here only as the old figure;
//   - peer, VTK polydata: the 49 lines as polydata in an offscreen render window, read back.
// Prints each side's frames per second by wall time and by the process's CPU time (all
// threads: llvmpipe renders on worker threads; the CPU figure does not depend on what else
// the machine runs, the wall figure is what a user sees on an idle machine). Needs an X
// server (VTK, Qt's xcb): run under xvfb-run (the bench_view target does). Timing is only
// printed, never asserted.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>
#include <string>

#include <QApplication>
#include <QImage>
#include <QPainter>
#include <QPixmap>
#include <QTest>

#include <benchmark/benchmark.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include "image_surface.hpp"
#include "main_window.hpp"
#include "pane_content.hpp"
#include "pane_item.hpp"
#include "raster_painter.hpp"
#include "scene.hpp"
#include "stick_pane.hpp"

namespace {

// CPU time of the whole process (every thread: Mesa's llvmpipe renders on worker threads),
// seconds: frames per CPU second does not depend on what else the machine runs.
double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Sets the counters: frames per wall second and per process CPU second.
void count_frames(benchmark::State& state, double cpu_start_s) {
  const double cpu = process_cpu_s() - cpu_start_s;
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_fps"] = static_cast<double>(state.iterations()) / cpu;
}

constexpr int kLandmarks = 50, kFrames = 300, kWidth = 800, kHeight = 600;

// 50 landmarks on a chain that runs forward at 8 m/s and waves (a deterministic synthetic body).
const kinelab_view::Scene& scene() {
  static const kinelab_view::Scene s = [] {
    kinelab_view::Scene sc;
    for (int l = 0; l < kLandmarks; ++l) sc.points.landmarks.push_back("m" + std::to_string(l));
    sc.points.fps = 200;
    sc.points.resize_missing(kFrames);
    for (int f = 0; f < kFrames; ++f)
      for (int l = 0; l < kLandmarks; ++l) {
        const double t = f / 200.0, u = l / double(kLandmarks - 1);
        sc.points.at(f, l) = Eigen::Vector3d(8 * t + 0.3 * std::sin(6 * u + 10 * t), 1.8 * u, 0.2 * std::cos(9 * u + 7 * t));
      }
    sc.model = kinelab::BodyModel{};
    sc.model->landmarks = sc.points.landmarks;
    for (int l = 1; l < kLandmarks; ++l) sc.model->links.push_back({sc.points.landmarks[l - 1], sc.points.landmarks[l], ""});
    sc.resolve_links();
    return sc;
  }();
  return s;
}

QApplication& app() {
  static int argc = 1;
  static char name[] = "bench_view";
  static char* argv[] = {name, nullptr};
  static QApplication* a = [] {
    kinelab_surface::use_surface_format();
    return new QApplication(argc, argv);
  }();
  return *a;
}

// A shown pane of the product at 800 x 600 in the free view.
struct ShownPane {
  kinelab_view::StickPane pane{&scene(), kinelab::render::Plane::invalid};
  ShownPane() {
    pane.resize(kWidth, kHeight);
    pane.set_orbit({30, 15});
    pane.show();
    (void)QTest::qWaitForWindowExposed(&pane);
  }
};

void BM_SurfaceCpuDevice(benchmark::State& state) {
  app();
  ShownPane shown;
  int f = 0;
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    shown.pane.set_frame(f++ % kFrames);
    const QImage shot = shown.pane.grabFramebuffer();  // paints, uploads, renders, reads back
    benchmark::DoNotOptimize(shot.constBits());
  }
  count_frames(state, cpu0);
}

// The whole window in four-pane mode at 1100 x 800 (the docs' screenshot's size): every
// frame shown as the slider shows it, the window grabbed (each pane's picture painted,
// uploaded, rendered and read back, the Qt widgets drawn around them).
void BM_FourPaneWindow(benchmark::State& state) {
  app();
  kinelab_view::MainWindow window;
  window.show_scene(scene());
  window.set_four_panes(true);
  window.resize(1100, 800);
  window.show();
  (void)QTest::qWaitForWindowExposed(&window);
  int f = 0;
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    window.show_frame_of_clock(f++ % kFrames);
    const QPixmap shot = window.grab();
    benchmark::DoNotOptimize(shot.cacheKey());
  }
  count_frames(state, cpu0);
}

// What every grab costs without a new picture (blit and read-back only).
void BM_GrabOnly(benchmark::State& state) {
  app();
  ShownPane shown;
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    const QImage shot = shown.pane.grabFramebuffer();
    benchmark::DoNotOptimize(shot.constBits());
  }
  count_frames(state, cpu0);
}

void BM_CpuDevicePaintOnly(benchmark::State& state) {
  app();
  ShownPane shown;  // only for its viewport (view, fitted zoom, size)
  const auto viewport = shown.pane.viewport();
  vtkNew<kinelab_view::PaneItem> item;
  item->set_size(kWidth, kHeight);
  item->label = shown.pane.label().toStdString();
  kinelab_draw::RasterPainter painter(item, kWidth, kHeight);
  int f = 0;
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    kinelab_view::fill_pane_content(scene(), viewport, f++ % kFrames, false, {}, item->content);
    painter.render();
    benchmark::DoNotOptimize(painter.image().rgb.data());
  }
  count_frames(state, cpu0);
}

void BM_PeerOpenGLContext2D(benchmark::State& state) {
  app();
  ShownPane shown;  // its viewport, as above
  const auto viewport = shown.pane.viewport();
  QVTKOpenGLNativeWidget widget;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  window->AddRenderer(renderer);
  vtkNew<kinelab_view::PaneItem> item;
  item->set_size(kWidth, kHeight);
  item->label = shown.pane.label().toStdString();
  vtkNew<vtkContextActor> actor;
  actor->GetScene()->AddItem(item);
  actor->GetScene()->SetRenderer(renderer);
  renderer->AddActor(actor);
  widget.setRenderWindow(window);
  window->GetInteractor()->SetInteractorStyle(nullptr);
  widget.resize(kWidth, kHeight);
  widget.show();
  (void)QTest::qWaitForWindowExposed(&widget);
  int f = 0;
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    kinelab_view::fill_pane_content(scene(), viewport, f++ % kFrames, false, {}, item->content);
    window->Render();
    const QImage shot = widget.grabFramebuffer();
    benchmark::DoNotOptimize(shot.constBits());
  }
  count_frames(state, cpu0);
}

// The viewer's pane before VTK's widget: QPainter through the same Viewport (the old paintEvent).
void paint_with_qpainter(QImage& image, const kinelab::render::Viewport& vp, Eigen::Index frame) {
  QPainter p(&image);
  p.fillRect(image.rect(), Qt::white);
  p.setRenderHint(QPainter::Antialiasing);
  const auto& s = scene();
  const auto qt = [](const Eigen::Vector2d& v) { return QPointF(v.x(), v.y()); };
  for (const auto& k : s.links) {
    if (!s.points.has(frame, k.from) || !s.points.has(frame, k.to)) continue;
    p.setPen(QPen(QColor(30, 30, 30), 2.0, Qt::SolidLine, Qt::RoundCap));
    if (const auto seg = vp.line(s.points.at(frame, k.from), s.points.at(frame, k.to))) p.drawLine(qt(seg->a), qt(seg->b));
  }
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(40, 40, 40));
  for (Eigen::Index l = 0; l < s.points.landmark_count(); ++l)
    if (s.points.has(frame, l)) p.drawEllipse(qt(vp.to_pixel(s.points.at(frame, l))), 2.5, 2.5);
  p.setPen(QColor(90, 90, 90));
  p.drawText(QPointF(8, 16), QStringLiteral("free"));
}

void BM_PeerQPainter(benchmark::State& state) {
  app();
  ShownPane shown;
  const auto viewport = shown.pane.viewport();
  QImage image(kWidth, kHeight, QImage::Format_ARGB32_Premultiplied);
  int f = 0;
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    paint_with_qpainter(image, viewport, f++ % kFrames);
    benchmark::DoNotOptimize(image.constBits());
  }
  count_frames(state, cpu0);
}

void BM_PeerVtkPolyData(benchmark::State& state) {
  const auto& pts = scene().points;
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(kLandmarks);
  vtkNew<vtkCellArray> lines;
  for (const auto& link : scene().links) {
    const vtkIdType ids[2] = {link.from, link.to};
    lines->InsertNextCell(2, ids);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetLines(lines);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLineWidth(2);
  actor->GetProperty()->SetColor(0.1, 0.1, 0.1);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(1, 1, 1);
  ren->AddActor(actor);
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->SetSize(kWidth, kHeight);
  win->AddRenderer(ren);
  ren->GetActiveCamera()->ParallelProjectionOn();
  vtkNew<vtkWindowToImageFilter> grab;  // one filter, re-run each frame (Modified)
  grab->SetInput(win);
  grab->ReadFrontBufferOff();
  int f = 0;
  bool placed = false;
  const double cpu0 = process_cpu_s();
  for (auto _ : state) {
    const int frame = f++ % kFrames;
    for (int l = 0; l < kLandmarks; ++l) {
      const Eigen::Vector3d p = pts.at(frame, l);
      points->SetPoint(l, p.x(), p.y(), p.z());
    }
    points->Modified();
    if (!placed) {
      ren->ResetCamera(0, 2.5, 0, 1.8, -0.3, 0.3);
      placed = true;
    }
    win->Render();
    grab->Modified();
    grab->Update();
    benchmark::DoNotOptimize(grab->GetOutput()->GetScalarPointer());
  }
  count_frames(state, cpu0);
}

BENCHMARK(BM_SurfaceCpuDevice)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_FourPaneWindow)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_GrabOnly)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_CpuDevicePaintOnly)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_PeerOpenGLContext2D)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_PeerQPainter)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_PeerVtkPolyData)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// Keeps each run's frames per second for the summary printed at the end.
class FpsReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      fps[r.benchmark_name()] = r.counters.at("fps");
      cpu_fps[r.benchmark_name()] = r.counters.at("cpu_fps");
    }
  }
  // "wall fps / CPU fps" of the run whose name has `part`.
  std::string of(const std::string& part) const {
    for (const auto& [name, v] : fps)
      if (name.find(part) != std::string::npos) {
        char text[64];
        std::snprintf(text, sizeof text, "%6.0f / %6.0f", v, cpu_fps.at(name));
        return text;
      }
    return "-";
  }
  std::map<std::string, double> fps, cpu_fps;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  FpsReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\n50 landmarks, frames/s by wall time / by the process's CPU time (every thread; each picture read back):\n"
              "  viewer pane, %d x %d: VTK Qt widget, CPU Context2D device, one upload + blit  %s  (target >= 60)\n"
              "  viewer window, four panes, 1100 x 800, grabbed whole                        %s\n"
              "  the grab alone (no new picture)                                             %s\n"
              "  the CPU device's painting alone                                             %s\n"
              "  peer: VTK Qt widget, OpenGL Context2D device (vtkContextActor)              %s\n"
              "  peer: the former QPainter pane into a QImage                                %s\n"
              "  peer: VTK polydata lines, offscreen window                                  %s\n",
              kWidth, kHeight, reporter.of("SurfaceCpu").c_str(), reporter.of("FourPane").c_str(),
              reporter.of("GrabOnly").c_str(), reporter.of("PaintOnly").c_str(), reporter.of("OpenGLContext2D").c_str(),
              reporter.of("QPainter").c_str(), reporter.of("PolyData").c_str());
  return 0;
}
