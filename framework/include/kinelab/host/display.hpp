#pragma once
/// \file
/// Whether a graphical display can be used, for StageSetup and StageContext.

namespace kinelab::host {

/// True when DISPLAY or WAYLAND_DISPLAY is set and not empty (false in CI and over ssh
/// without X forwarding).
bool display_available();

}  // namespace kinelab::host
