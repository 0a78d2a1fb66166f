// bench_filter: kinelab's zero-lag Butterworth over a capture (15 landmarks × 3 coordinates)
// and Winter's residual analysis of one coordinate, against scipy.signal.filtfilt on the same
// data (filtfilt_scipy.py). Prints each CPU time and the ratios at the end; nothing is asserted
// (CPU time on both sides, so that other load on the machine does not skew the ratio).
#include <benchmark/benchmark.h>

#include "support/peer_run.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <random>
#include <string>

#include <kinelab/math/butterworth.hpp>
#include <kinelab/math/residual_analysis.hpp>

namespace {

constexpr double kFs = 200.0, kCutoff = 8.0;
constexpr int kOrder = 4;
constexpr Eigen::Index kColumns = 45;  // 15 landmarks × X, Y, Z

// A gait-like signal with 2 mm noise per column.
const Eigen::MatrixXd& capture(Eigen::Index frames) {
  static std::map<Eigen::Index, Eigen::MatrixXd> cache;
  auto& m = cache[frames];
  if (m.size() == 0) {
    std::mt19937 rng(1);
    std::normal_distribution<double> noise(0.0, 0.002);
    m.resize(frames, kColumns);
    for (Eigen::Index c = 0; c < kColumns; ++c)
      for (Eigen::Index i = 0; i < frames; ++i) {
        const double t = static_cast<double>(i) / kFs;
        m(i, c) = 0.5 * std::sin(2 * std::numbers::pi * (1.0 + 0.01 * c) * t) + 0.05 * std::sin(12.0 * t + c) + noise(rng);
      }
  }
  return m;
}

Eigen::MatrixXd filter_all(const Eigen::MatrixXd& x) {
  const auto d = kinelab::math::design_zero_lag_butterworth(kOrder, kCutoff, kFs);
  Eigen::MatrixXd y(x.rows(), x.cols());
  for (Eigen::Index c = 0; c < x.cols(); ++c) y.col(c) = kinelab::math::filtfilt(d, x.col(c));
  return y;
}

void BM_Filtfilt(benchmark::State& state) {
  const Eigen::MatrixXd& x = capture(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(filter_all(x));
  state.SetItemsProcessed(state.iterations() * x.size());
}

void BM_ResidualAnalysis(benchmark::State& state) {
  const Eigen::VectorXd col = capture(state.range(0)).col(0);
  for (auto _ : state) benchmark::DoNotOptimize(kinelab::math::residual_analysis({col}, kFs));
}

using kinelab::bench::RecordingReporter;

std::string run_scipy(Eigen::Index frames) {
  const Eigen::MatrixXd& x = capture(frames);
  const Eigen::MatrixXd y = filter_all(x);
  const auto file = std::filesystem::temp_directory_path() / ("kinelab_bench_filter_" + std::to_string(frames) + ".bin");
  {
    std::ofstream os(file, std::ios::binary);
    const double header[5] = {static_cast<double>(frames), static_cast<double>(kColumns), kFs, kCutoff, kOrder};
    os.write(reinterpret_cast<const char*>(header), sizeof header);
    os.write(reinterpret_cast<const char*>(x.data()), static_cast<std::streamsize>(x.size() * sizeof(double)));
    os.write(reinterpret_cast<const char*>(y.data()), static_cast<std::streamsize>(y.size() * sizeof(double)));
  }
  const std::string cmd = std::string(KINELAB_BENCH_PYTHON) + " " + KINELAB_BENCH_SCIPY_SCRIPT + " " + file.string();
  const std::string out = kinelab::bench::run_peer(cmd);
  std::filesystem::remove(file);
  return out;
}


}  // namespace

int main(int argc, char** argv) {
  const std::vector<Eigen::Index> sizes{1000, 100000};
  for (Eigen::Index n : sizes) {
    benchmark::RegisterBenchmark(("kinelab/filtfilt/frames:" + std::to_string(n)).c_str(), BM_Filtfilt)
        ->Arg(n)->Unit(benchmark::kMillisecond)->MinTime(0.5);
    benchmark::RegisterBenchmark(("kinelab/residual/frames:" + std::to_string(n)).c_str(), BM_ResidualAnalysis)
        ->Arg(n)->Unit(benchmark::kMillisecond)->MinTime(0.5);
  }
  benchmark::Initialize(&argc, argv);
  RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  std::printf("\nZero-lag Butterworth (order %d, %g Hz at %g Hz) of %lld columns, and residual analysis of one column\n",
              kOrder, kCutoff, kFs, static_cast<long long>(kColumns));
  std::printf("%-8s %13s %13s %9s %13s %13s %9s %10s\n", "frames", "kinelab ff s", "scipy ff s", "x scipy", "kinelab ra s",
              "scipy ra s", "x scipy", "max diff");
  for (Eigen::Index n : sizes) {
    const std::string s = std::to_string(n);
    const double kf = reporter.cpu_s("kinelab/filtfilt/frames:" + s + "/");
    const double kr = reporter.cpu_s("kinelab/residual/frames:" + s + "/");
    const std::string out = run_scipy(n);
    const double sf = kinelab::bench::peer_field(out, "seconds_filtfilt"), sr = kinelab::bench::peer_field(out, "seconds_residual"), diff = kinelab::bench::peer_field(out, "max_diff");
    std::printf("%-8lld %13.5f %13.5f %9.2f %13.5f %13.5f %9.2f %10.1e\n", static_cast<long long>(n), kf, sf, sf / kf, kr,
                sr, sr / kr, diff);
    if (std::isnan(sf)) std::printf("  scipy script output: %s\n", out.c_str());
  }
  std::printf("(CPU seconds per run, both sides; x scipy: how many times faster kinelab is, one thread; max diff: max |scipy - kinelab| on the same data)\n");
  benchmark::Shutdown();
  return 0;
}
