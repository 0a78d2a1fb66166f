#include "x_display.hpp"

#include <cstdlib>

#include <X11/Xlib.h>

#include <kinelab/error.hpp>

namespace kinelab_stick {

void require_x_server(const std::string& plugin_name) {
  const char* display = std::getenv("DISPLAY");
  const std::string shown = display && *display ? std::string(display) : std::string("unset");
  if (!display || !*display)
    throw kinelab::DataError(plugin_name + " draws with VTK, which needs an X server, and DISPLAY is unset: run under a "
                             "virtual display, e.g. `xvfb-run -a kinelab run CONFIG` (Debian packages xvfb xauth)");
  Display* x = XOpenDisplay(nullptr);
  if (!x)
    throw kinelab::DataError(plugin_name + " draws with VTK, which needs an X server, and DISPLAY=" + shown +
                             " cannot be opened: run under a virtual display, e.g. `xvfb-run -a kinelab run CONFIG`");
  XCloseDisplay(x);
}

}  // namespace kinelab_stick
