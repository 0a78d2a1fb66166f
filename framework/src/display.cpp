#include "kinelab/host/display.hpp"

#include <cstdlib>
#include <initializer_list>

namespace kinelab::host {

bool display_available() {
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"}) {
    const char* value = std::getenv(name);
    if (value && *value) return true;
  }
  return false;
}

}  // namespace kinelab::host
