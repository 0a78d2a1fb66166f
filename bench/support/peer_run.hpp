#pragma once
// What the benchmarks share: running a peer (a numpy/SciPy script) in the same benchmark
// run and reading the `key=value` figures it prints, and a reporter that keeps each
// benchmark's per-iteration times so ratios can be printed after the runs.
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

namespace kinelab::bench {

/// Runs `command` through the shell and returns what it printed on standard output.
inline std::string run_peer(const std::string& command) {
  std::string out;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, pipe)) out += buf;
    pclose(pipe);
  }
  return out;
}

/// The number after "key=" in a peer's output, NaN when it is not there.
inline double peer_field(const std::string& text, const std::string& key) {
  const auto at = text.find(key + "=");
  return at == std::string::npos ? std::nan("") : std::stod(text.substr(at + key.size() + 1));
}

/// Console output as usual, plus the wall and CPU seconds per iteration of every run.
class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs)
      if (r.iterations > 0) {
        real[r.benchmark_name()] = r.real_accumulated_time / static_cast<double>(r.iterations);
        cpu[r.benchmark_name()] = r.cpu_accumulated_time / static_cast<double>(r.iterations);
      }
    ConsoleReporter::ReportRuns(runs);
  }
  /// The time of the run whose name starts with `prefix` (Google Benchmark appends
  /// "/min_time:..." and the like to registered names); NaN when there is none.
  static double find(const std::map<std::string, double>& m, const std::string& prefix) {
    for (const auto& [name, s] : m)
      if (name.rfind(prefix, 0) == 0) return s;
    return std::nan("");
  }
  double real_s(const std::string& prefix) const { return find(real, prefix); }
  double cpu_s(const std::string& prefix) const { return find(cpu, prefix); }
  std::map<std::string, double> real, cpu;
};

}  // namespace kinelab::bench
