// kinelab-digitize (run as `kinelab digitize`): the digitizer's command line.
#include <cstdlib>
#include <iostream>
#include <string>

#include <QApplication>
#include <QTimer>

#include "image_surface.hpp"
#include "main_window.hpp"

namespace {

constexpr const char* kHelp = R"(kinelab digitize - digitize one camera's landmarks, frame by frame

Usage:
  kinelab digitize FRAMES [--out POINTS.csv] [--model MODEL.yaml] [--camera NAME] [--fps HZ]
                   [--points FILE [--points-format points2d|dltdv|deeplabcut]]
                   [--frame N] [--zoom FACTOR] [--screenshot FILE.png]

FRAMES is a folder of PNG/JPEG/TIFF frames (natural order: frame2 before frame10) or a
video file (FFmpeg; exact frame seeking). The landmarks come from the body model
(default configs/models/hurdler.yaml). Every change is written at once to POINTS.csv
(what input.points2d reads; default <FRAMES name>.points2d.csv in the current folder)
and to POINTS.csv.session (position, settings, undo history): run the same command
again after a crash or a kill and the session resumes where it stopped.

--points opens an existing file for correction (its format is guessed when not given).
--frame N starts at frame N (1-based) instead of where the session stood.
--zoom FACTOR zooms the view about the current point once the window is shown.
--screenshot saves a picture of the window once it is shown, then quits.

Keys are shown in the menus. Exit status: 0 success, 2 usage error or a file that
cannot be opened.
)";

}  // namespace

int main(int argc, char** argv) {
  kinelab_digitize::DigitizerOptions options;
  options.model = "configs/models/hurdler.yaml";
  std::string screenshot;
  long start_frame = 0;
  double zoom = 0.0;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "-h" || a == "--help") {
        std::cout << kHelp;
        return 0;
      } else if (a == "--out") options.out = value();
      else if (a == "--model") options.model = value();
      else if (a == "--camera") options.camera = value();
      else if (a == "--fps") {
        const std::string v = value();
        char* end = nullptr;
        options.fps = std::strtod(v.c_str(), &end);
        if (end != v.c_str() + v.size() || !(options.fps > 0)) throw std::invalid_argument("--fps needs a positive number, got '" + v + "'");
      } else if (a == "--points") options.points = value();
      else if (a == "--points-format") options.points_format = value();
      else if (a == "--screenshot") screenshot = value();
      else if (a == "--zoom") {
        const std::string v = value();
        char* end = nullptr;
        zoom = std::strtod(v.c_str(), &end);
        if (end != v.c_str() + v.size() || !(zoom > 0) || zoom > 100) throw std::invalid_argument("--zoom needs a factor in (0, 100], got '" + v + "'");
      } else if (a == "--frame") {
        const std::string v = value();
        char* end = nullptr;
        start_frame = std::strtol(v.c_str(), &end, 10);
        if (end != v.c_str() + v.size() || start_frame < 1) throw std::invalid_argument("--frame needs a frame number from 1, got '" + v + "'");
      }
      else if (!a.empty() && a[0] == '-') throw std::invalid_argument("unknown option '" + a + "'");
      else if (options.frames.empty()) options.frames = a;
      else throw std::invalid_argument("one FRAMES folder or video only, got '" + a + "' too");
    }
    if (options.frames.empty()) throw std::invalid_argument("name the FRAMES (a folder of images or a video)");
  } catch (const std::invalid_argument& e) {
    std::cerr << "kinelab digitize: error: " << e.what() << "\n(see 'kinelab digitize --help')\n";
    return 2;
  }
  if (options.out.empty()) options.out = options.frames.filename().replace_extension().string() + ".points2d.csv";
  // Without a display Qt's platform plugin aborts the process: refuse clearly instead.
  const auto set = [](const char* name) { const char* v = std::getenv(name); return v && *v; };
  if (!set("DISPLAY") && !set("WAYLAND_DISPLAY") && !set("QT_QPA_PLATFORM")) {
    std::cerr << "kinelab digitize: error: no display (DISPLAY is not set); the digitizer is a window: run it on a "
                 "desktop, over ssh -X, or under xvfb-run for scripts\n";
    return 2;
  }
  kinelab_surface::use_surface_format();  // VTK's OpenGL format, before the QApplication
  QApplication app(argc, argv);
  if (!kinelab_surface::surface_available()) {
    std::cerr << "kinelab digitize: error: " << kinelab_surface::surface_unavailable_message() << "\n";
    return 2;
  }
  try {
    kinelab_digitize::MainWindow window(options);
    if (start_frame > 0) window.go_to_frame(start_frame - 1);
    window.show();
    if (zoom > 0) QTimer::singleShot(100, &window, [&] { window.zoom_on_current(zoom); });
    if (!screenshot.empty()) {
      QTimer::singleShot(300, &window, [&] {
        if (!window.grab().save(QString::fromStdString(screenshot))) {
          std::cerr << "kinelab digitize: error: cannot write " << screenshot << "\n";
          QApplication::exit(2);
        } else {
          QApplication::exit(0);
        }
      });
    }
    return QApplication::exec();
  } catch (const std::exception& e) {
    std::cerr << "kinelab digitize: error: " << e.what() << "\n";
    return 2;
  }
}
