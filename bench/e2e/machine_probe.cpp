// bench_e2e_probe: facts about this machine for run_e2e.py's machine line, so that figures
// from two machines can be compared.
//
//   bench_e2e_probe                      the instruction set of the triangulation kernel
//                                        that kinelab's toolkit chooses here
//                                        (kinelab::dlt::detail::triangulation_kernel():
//                                        avx512, avx2 or baseline, or what
//                                        KINELAB_TRIANGULATION_KERNEL forces)
//   bench_e2e_probe --fresh-memory MB    what first touching MB MiB of fresh memory costs
//                                        in system time (docs/benchmarks.md, "System time
//                                        on this VM"), one line:
//       fresh=<ms> idle=<ms> reporting=<on|off|unknown>
//     fresh: the median over 3 child processes of the system time a child spends touching
//            MB MiB (one mapping, advised MADV_HUGEPAGE as kinelab's heap is), each started
//            right after another child freed as much: memory the kernel has just had back;
//     idle:  the same with 3 s of idleness before each child: long enough for a virtual
//            machine with free page reporting (virtio-balloon feature 5) to hand the freed
//            memory to the hypervisor, which the next process then pays for page by page;
//     reporting: whether this machine's balloon device reports free pages.
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

#include "kinelab/error.hpp"
#include "math/triangulation_kernel.hpp"

namespace {

/// Touches `bytes` of a fresh mapping, one write per 4 KiB page, and exits.
[[noreturn]] void touch_and_exit(std::size_t bytes) {
  void* p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) ::_exit(2);
  ::madvise(p, bytes, MADV_HUGEPAGE);  // as kinelab's heap (framework/src/process_memory.cpp)
  auto* bytes_p = static_cast<volatile char*>(p);
  for (std::size_t i = 0; i < bytes; i += 4096) bytes_p[i] = 1;
  ::_exit(0);
}

/// System time (ms) of a child that touches `bytes`; negative when the child failed.
double child_system_ms(std::size_t bytes) {
  const pid_t pid = ::fork();
  if (pid < 0) return -1.0;
  if (pid == 0) touch_and_exit(bytes);
  int status = 0;
  struct rusage usage {};
  if (::wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1.0;
  return static_cast<double>(usage.ru_stime.tv_sec) * 1e3 + static_cast<double>(usage.ru_stime.tv_usec) / 1e3;
}

double median_of_3(std::array<double, 3> v) {
  std::sort(v.begin(), v.end());
  return v[1];
}

/// "on", "off" or "unknown": bit 5 (VIRTIO_BALLOON_F_REPORTING) of a virtio balloon's features.
std::string free_page_reporting() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path devices = "/sys/bus/virtio/devices";
  if (!fs::is_directory(devices, ec)) return "unknown";
  bool balloon = false;
  for (const auto& d : fs::directory_iterator(devices, ec)) {
    std::string id, features;
    std::ifstream(d.path() / "device") >> id;
    if (id != "0x0005") continue;  // virtio device id 5: memory balloon
    balloon = true;
    std::ifstream(d.path() / "features") >> features;
    if (features.size() > 5 && features[5] == '1') return "on";
  }
  return balloon ? "off" : "unknown";
}

int fresh_memory(const char* megabytes) {
  char* end = nullptr;
  const long mb = std::strtol(megabytes, &end, 10);
  if (end == megabytes || *end != '\0' || mb < 1 || mb > 4096) {
    std::cerr << "bench_e2e_probe: --fresh-memory wants a size in MiB from 1 to 4096, not '" << megabytes << "'\n";
    return 2;
  }
  const std::size_t bytes = static_cast<std::size_t>(mb) << 20;
  std::array<double, 3> fresh{}, idle{};
  for (auto& f : fresh) {
    if (child_system_ms(bytes) < 0) return 1;  // frees `bytes` for the measured child
    f = child_system_ms(bytes);
  }
  for (auto& i : idle) {
    std::this_thread::sleep_for(std::chrono::seconds(3));
    i = child_system_ms(bytes);
  }
  if (std::min(*std::min_element(fresh.begin(), fresh.end()), *std::min_element(idle.begin(), idle.end())) < 0) {
    std::cerr << "bench_e2e_probe: a child that touches " << mb << " MiB failed\n";
    return 1;
  }
  std::printf("fresh=%.0f idle=%.0f reporting=%s\n", median_of_3(fresh), median_of_3(idle), free_page_reporting().c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--fresh-memory") return fresh_memory(argv[2]);
  if (argc != 1) {
    std::cerr << "usage: bench_e2e_probe [--fresh-memory MB]\n";
    return 2;
  }
  try {
    std::cout << kinelab::dlt::detail::triangulation_kernel() << "\n";
  } catch (const kinelab::Error& e) {
    std::cerr << "bench_e2e_probe: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
