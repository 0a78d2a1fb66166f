#pragma once
/// \file
/// The display a run's stages see: whether one can be used (StageSetup, StageContext), and
/// a virtual X display (Xvfb) the host starts for a run whose stages declare
/// `needs_display` when there is none. Debian's VTK has only X (no OSMesa, no EGL) and
/// aborts the process without a server, so the host provides one or refuses before the
/// first stage (docs/architecture.md, "Display").

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace kinelab::host {

/// True when DISPLAY or WAYLAND_DISPLAY is set and not empty (false in CI and over ssh
/// without X forwarding).
bool display_available();

/// True when DISPLAY is set and not empty: what a `needs_display` plugin (X only) needs.
bool x_display_available();

/// The first executable file named `name` in the folders of PATH, or nullopt.
std::optional<std::filesystem::path> find_in_path(const std::string& name);

/// What a user without a display and without Xvfb can do, one sentence.
std::string virtual_display_advice();

/// An Xvfb server started for this process, on a display number it picked itself
/// (`-displayfd`), with a private MIT-MAGIC-COOKIE-1 (`-auth`) and no TCP. This process holds
/// one X connection to it, and it runs with `-terminate`: it never resets under a stage
/// while the run lasts, and it exits by itself when this process ends, however it ends
/// (SIGKILL, abort). While it lives, DISPLAY and XAUTHORITY name it; the destructor restores
/// them, stops the server (SIGTERM, then SIGKILL after 2 s) and reaps it. A second Ctrl-C,
/// which ends the process at once, kills it too (kill_virtual_display_for_exit).
class VirtualDisplay {
 public:
  /// Starts `xvfb` (posix_spawn, an argument vector) and waits until it accepts clients,
  /// at most `timeout`. Throws std::runtime_error naming what failed (with Xvfb's last
  /// line of stderr when it exited).
  static std::unique_ptr<VirtualDisplay> start(const std::filesystem::path& xvfb,
                                               std::chrono::milliseconds timeout = std::chrono::seconds(15));
  VirtualDisplay(const VirtualDisplay&) = delete;
  VirtualDisplay& operator=(const VirtualDisplay&) = delete;
  ~VirtualDisplay();

  /// ":N", the value DISPLAY has while this lives.
  const std::string& name() const { return name_; }
  pid_t pid() const { return pid_; }
  /// The Xvfb executable it was started from.
  const std::filesystem::path& executable() const { return xvfb_; }

 private:
  VirtualDisplay() = default;
  pid_t pid_ = -1;
  int connection_ = -1;  // the X connection this process holds (see above)
  std::string name_;
  std::filesystem::path xvfb_;
  std::filesystem::path dir_;  // private folder of the cookie file and Xvfb's stderr
  std::optional<std::string> old_display_, old_xauthority_;
};

/// A virtual display for `needs` (e.g. "stages 'draw'", the subject of "need a display") when
/// this process has no X display: nullptr when DISPLAY is set, else a started VirtualDisplay.
/// Throws std::runtime_error saying what to do: "<needs> need a display, there is none and no
/// Xvfb on PATH: ..." or why Xvfb did not start, "; or ..." (virtual_display_advice).
std::unique_ptr<VirtualDisplay> virtual_display_unless_x(const std::string& needs);

/// Async-signal-safe: sends SIGKILL to the running VirtualDisplay's server, if any (for a
/// signal handler that is about to _exit).
void kill_virtual_display_for_exit() noexcept;

}  // namespace kinelab::host
