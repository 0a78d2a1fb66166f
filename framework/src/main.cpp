// kinelab: the host program. Everything is in kinelab_host; see cli.cpp.
#include <malloc.h>

#include "kinelab/host/cli.hpp"

int main(int argc, char** argv) {
  // Stages free large buffers (CSV text, resampled tracks) that glibc would otherwise keep
  // resident once its dynamic mmap threshold has grown; a fixed 1 MiB threshold returns
  // them to the system and keeps the peak memory of long captures down.
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
  return kinelab::host::run_cli(argc, argv);
}
