#include "x_display.hpp"

#include <chrono>
#include <cstdlib>
#include <mutex>
#include <thread>

#include <X11/Xlib.h>

#include <kinelab/error.hpp>

namespace kinelab_draw {

namespace {

// An X server resets when its last client disconnects and refuses connections while it
// does (xvfb-run starts Xvfb without -noreset). A render window closes its connection when
// it is destroyed, so the next stage's window could meet a resetting server and VTK would
// abort. One connection held open for the life of the process keeps the server from
// resetting; it is opened once and deliberately never closed.
Display* keep_alive = nullptr;
std::mutex keep_alive_mutex;

Display* open_with_retries() {
  // A server that is resetting accepts again within milliseconds; 40 × 50 ms is ample.
  for (int attempt = 0; attempt < 40; ++attempt) {
    if (Display* x = XOpenDisplay(nullptr)) return x;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return nullptr;
}

}  // namespace

void require_x_server(const std::string& plugin_name) {
  const std::lock_guard lock(keep_alive_mutex);
  if (keep_alive) return;
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
    throw kinelab::DataError(plugin_name + " draws with VTK, which needs an X server, and DISPLAY is unset: run under a "
                             "virtual display, e.g. `xvfb-run -a kinelab run CONFIG` (Debian packages xvfb xauth)");
  keep_alive = open_with_retries();
  if (!keep_alive)
    throw kinelab::DataError(plugin_name + " draws with VTK, which needs an X server, and DISPLAY=" + display +
                             " cannot be opened: run under a virtual display, e.g. `xvfb-run -a kinelab run CONFIG`");
}

}  // namespace kinelab_draw
