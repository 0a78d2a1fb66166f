// kinelab-view: the 3D viewer (`kinelab view RUN_FOLDER|FILE`, docs/viewing.md).
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <QApplication>
#include <QTimer>

#include "kinelab/host/display.hpp"

#include "image_surface.hpp"
#include "main_window.hpp"
#include "orbit.hpp"
#include "picture_saver.hpp"
#include "scene_loader.hpp"
#include "stick_pane.hpp"

namespace {

constexpr const char* kUsage =
    "usage: kinelab view [--model FILE] [--single] [--trajectories] [--phi DEG] [--theta DEG] [--frame N]\n"
    "                    [--pick A-B,C-D] [--save FILE.png|FILE.svg] [--screenshot FILE.png]\n"
    "                    RUN_FOLDER|POINTS.csv|FILE.c3d\n"
    "  RUN_FOLDER    a folder `kinelab run --out` wrote: points3d.csv, events.csv, run.json's model\n"
    "  --model FILE  the body model (its stick links), instead of run.json's\n"
    "  --single      the free view alone instead of the four panes\n"
    "  --trajectories  draw the landmarks' paths over the trial\n"
    "  --phi, --theta  the free view's viewpoint, degrees (paper eqs 1-3)\n"
    "  --frame N     the frame shown first (0-based row)\n"
    "  --save FILE   write the picture at that frame as the pipeline draws it (four panes: render.four_pane;\n"
    "                --single: render.stick), with --trajectories and --pick, and exit; needs no display\n"
    "                (without DISPLAY it starts a private Xvfb, as `kinelab run` does)\n"
    "  --pick A-B,C-D  pick two links (landmark pairs) as if clicked, to show their angle\n"
    "  --screenshot FILE.png  show the window, save a picture of it, and exit (docs/images)\n";

int fail(const std::string& message, int code = 2) {
  std::cerr << "kinelab view: error: " << message << "\n";
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path target, model, save, screenshot;
  std::string pick;
  bool single = false, trajectories = false;
  kinelab_view::Orbit orbit;
  long frame = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::optional<std::string> {
      if (i + 1 >= argc) return std::nullopt;
      return std::string(argv[++i]);
    };
    try {
      if (a == "-h" || a == "--help") {
        std::cout << kUsage;
        return 0;
      } else if (a == "--single") {
        single = true;
      } else if (a == "--trajectories") {
        trajectories = true;
      } else if (a == "--model" || a == "--save" || a == "--phi" || a == "--theta" || a == "--frame" ||
                 a == "--screenshot" || a == "--pick") {
        const auto v = value();
        if (!v) return fail(a + " needs a value\n" + kUsage);
        if (a == "--model") model = *v;
        else if (a == "--save") save = *v;
        else if (a == "--screenshot") screenshot = *v;
        else if (a == "--pick") pick = *v;
        else if (a == "--phi") orbit.phi_deg = kinelab_view::wrap_degrees(std::stod(*v));
        else if (a == "--theta") orbit.theta_deg = std::stod(*v);
        else frame = std::stol(*v);
      } else if (!a.empty() && a[0] == '-') {
        return fail("unknown option " + a + "\n" + kUsage);
      } else if (target.empty()) {
        target = a;
      } else {
        return fail("one run folder or file, not two (" + target.string() + ", " + a + ")");
      }
    } catch (const std::exception&) {
      return fail(a + ": not a number");
    }
  }
  if (orbit.theta_deg < -90 || orbit.theta_deg > 90) return fail("--theta must be within -90..90 degrees");

  if (!save.empty()) {  // no window: load, draw with render.stick, exit
    if (target.empty()) return fail("--save needs a run folder or file");
    try {
      const auto scene = kinelab_view::load_scene(target, model);
      if (frame < 0 || frame >= scene.points.frames())
        return fail("--frame " + std::to_string(frame) + " is outside 0.." + std::to_string(scene.points.frames() - 1));
      // No window: the four panes of a 1600 x 1200 picture (or the free view alone, 1600 x
      // 900), each fitted to the whole trial as a pane of the window is before any zoom.
      const kinelab::render::PaneSize whole = single ? kinelab::render::PaneSize{1600, 900}
                                                     : kinelab::render::PaneSize{1600, 1200};
      const kinelab::render::PaneSize pane = single ? whole : kinelab::render::PaneSize{800, 600};
      kinelab_view::SavedView saved;
      saved.view = orbit.view();
      saved.zoom = kinelab_view::fit_zoom(scene.points, orbit.view(), pane);
      saved.frame = frame;
      saved.width_px = whole.width_px;
      saved.height_px = whole.height_px;
      saved.four_panes = !single;
      const kinelab::render::Plane planes[3] = {kinelab::render::Plane::sagittal, kinelab::render::Plane::frontal,
                                                kinelab::render::Plane::transverse};
      for (std::size_t k = 0; k < 3; ++k)
        saved.pane_zooms[k] = kinelab_view::fit_zoom(scene.points, kinelab::render::plane_view(planes[k]), pane);
      saved.pane_zooms[3] = saved.zoom;
      saved.trajectories = trajectories;
      if (!pick.empty()) {
        const auto [a, b] = kinelab_view::links_by_names(scene, pick);
        for (const auto i : {a, b}) saved.highlight.emplace_back(scene.links[i].from_name, scene.links[i].to_name);
      }
      // render.stick and render.four_pane draw with VTK, which needs an X server: without
      // one, a private Xvfb for the save, as `kinelab run` starts for its render stages
      // (throws, saying what to install, when there is no Xvfb).
      const auto display = kinelab::host::virtual_display_unless_x("--save's renderers (VTK)");
      kinelab_view::save_view_picture(scene, saved, save);
      std::cout << "wrote " << save.string() << "\n";
      return 0;
    } catch (const std::exception& e) {
      return fail(e.what(), 1);
    }
  }

  // Read the input before a window is made: a bad folder or file is an error, not a crash.
  std::optional<kinelab_view::Scene> scene;
  if (!target.empty()) {
    try {
      scene = kinelab_view::load_scene(target, model);
    } catch (const std::exception& e) {
      return fail(e.what(), 1);
    }
  }
  const auto unset = [](const char* name) { const char* v = std::getenv(name); return !v || !*v; };
  if (unset("DISPLAY") && unset("WAYLAND_DISPLAY") && unset("QT_QPA_PLATFORM"))
    return fail("the viewer needs a display (DISPLAY is not set): run it on a desktop or under xvfb-run, "
                "or write a picture without a window with --save FILE", 1);
  kinelab_surface::use_surface_format();  // VTK's OpenGL format, before the QApplication
  QApplication app(argc, argv);
  if (!kinelab_surface::surface_available()) return fail(kinelab_surface::surface_unavailable_message(), 1);
  kinelab_view::MainWindow window;
  window.set_four_panes(!single);
  window.free_pane()->set_orbit(orbit);
  if (trajectories) window.set_trajectories(true);
  if (scene) {
    if (frame < 0 || frame >= scene->points.frames())
      return fail("--frame " + std::to_string(frame) + " is outside 0.." + std::to_string(scene->points.frames() - 1));
    window.show_scene(std::move(*scene));
    window.show_frame_of_clock(frame);
    try {
      if (!pick.empty()) window.pick_by_names(pick);
    } catch (const std::exception& e) {
      return fail(e.what());
    }
  }
  window.show();
  if (!screenshot.empty()) {
    QTimer::singleShot(700, &window, [&] {
      const bool ok = window.grab().save(QString::fromStdString(screenshot.string()));
      if (ok) std::cout << "wrote " << screenshot.string() << "\n";
      else std::cerr << "kinelab view: error: cannot write " << screenshot.string() << "\n";
      QApplication::exit(ok ? 0 : 1);
    });
  }
  return QApplication::exec();
}
