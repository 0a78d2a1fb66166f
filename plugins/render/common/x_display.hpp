#pragma once
// Whether an X server can be opened: Debian's VTK renders only through X (no OSMesa, no
// EGL) and aborts the process without one, so the render.* plugins check first.
#include <string>

namespace kinelab_draw {

/// Throws kinelab::DataError naming what to do (run under xvfb-run) when no X server can be
/// opened on $DISPLAY. The first success keeps one connection open for the life of the
/// process, so the server does not reset between two stages' windows (see the .cpp).
void require_x_server(const std::string& plugin_name);

}  // namespace kinelab_draw
