// matrix_to_euler vs Eigen's MatrixBase::eulerAngles on the same 100 000 rotations, and the
// throughput of metric.euler's computation (frames, angles, continuity, interpolation and
// both angular velocities). Ratios are printed after the table.
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>

#include <kinelab/math/euler.hpp>

#include "segment_euler.hpp"

namespace km = kinelab::math;

namespace {

const std::vector<Eigen::Matrix3d>& rotations() {
  static const std::vector<Eigen::Matrix3d> r = [] {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    std::vector<Eigen::Matrix3d> v;
    for (int i = 0; i < 100000; ++i) v.push_back(km::euler_to_matrix(km::EulerSequence::XYZ, {u(rng), u(rng), u(rng)}));
    return v;
  }();
  return r;
}

void BM_KinelabMatrixToEuler(benchmark::State& state, km::EulerSequence s) {
  const auto& r = rotations();
  for (auto _ : state)
    for (const auto& m : r) benchmark::DoNotOptimize(km::matrix_to_euler(s, m));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(r.size()));
}

void BM_EigenEulerAngles(benchmark::State& state, int a0, int a1, int a2) {
  const auto& r = rotations();
  for (auto _ : state)
    for (const auto& m : r) benchmark::DoNotOptimize(m.eulerAngles(a0, a1, a2));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(r.size()));
}

void BM_SegmentEuler(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  kinelab::Points3D p;
  p.landmarks = {"hip", "knee", "ankle"};
  p.fps = 200.0;
  p.resize_missing(n);
  for (Eigen::Index f = 0; f < n; ++f) {
    const double t = static_cast<double>(f) / p.fps;
    const Eigen::Matrix3d r = km::euler_to_matrix(km::EulerSequence::XYX, {std::sin(t), 1.0 + 0.5 * std::sin(2 * t), std::cos(3 * t)});
    const Eigen::Vector3d hip(t, 0.9, 0.0);
    const Eigen::Vector3d knee = hip - 0.45 * r.col(1);
    p.at(f, 0) = hip;
    p.at(f, 1) = knee;
    p.at(f, 2) = knee - 0.42 * (r * Eigen::Vector3d(-std::sin(0.7), std::cos(0.7), 0.0));
  }
  kinelab_euler::SegmentEulerOptions options;
  options.singular_threshold_rad = 0.5 * std::numbers::pi / 180.0;
  for (auto _ : state) benchmark::DoNotOptimize(kinelab_euler::segment_euler(p, {0, 1, 1, 2}, options));
  state.SetItemsProcessed(state.iterations() * n);
}

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) time_[r.benchmark_name()] = r.GetAdjustedCPUTime();
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    auto ratio = [&](const std::string& ours, const std::string& peer) {
      if (time_.count(ours) && time_.count(peer))
        std::printf("%s / %s = %.2f (CPU-time ratio; < 1 means kinelab is faster)\n", ours.c_str(), peer.c_str(),
                    time_[ours] / time_[peer]);
    };
    ratio("kinelab_matrix_to_euler/XYZ", "eigen_eulerAngles/XYZ");
    ratio("kinelab_matrix_to_euler/XYX", "eigen_eulerAngles/XYX");
  }

 private:
  std::map<std::string, double> time_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("kinelab_matrix_to_euler/XYZ", BM_KinelabMatrixToEuler, km::EulerSequence::XYZ);
  benchmark::RegisterBenchmark("eigen_eulerAngles/XYZ", BM_EigenEulerAngles, 0, 1, 2);
  benchmark::RegisterBenchmark("kinelab_matrix_to_euler/XYX", BM_KinelabMatrixToEuler, km::EulerSequence::XYX);
  benchmark::RegisterBenchmark("eigen_eulerAngles/XYX", BM_EigenEulerAngles, 0, 1, 0);
  benchmark::RegisterBenchmark("metric_euler_segment", BM_SegmentEuler)->Arg(10000);
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
