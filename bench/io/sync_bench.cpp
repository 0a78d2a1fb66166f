// Rate unification throughput: sync.spline's resampling (kinelab_sync::resample, natural
// cubic splines per landmark and coordinate) of a 75 fps camera, 20 000 frames x 30
// landmarks, onto a 150 Hz base (~40 000 samples, every one interpolated: the camera's
// sync frame is fractional), one and two threads; scipy's CubicSpline does the same in
// sync_scipy.py, run from here, and the ratio and the largest difference are printed.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <benchmark/benchmark.h>

#include "support/peer_run.hpp"

#include "rate_unification.hpp"

namespace {

constexpr int kLandmarks = 30;
constexpr Eigen::Index kFrames = 20000;
constexpr double kFps = 75.0, kRate = 150.0, kSync = 0.4;

const kinelab::Points2D& camera() {
  static const kinelab::Points2D p = [] {
    kinelab::Points2D c;
    c.camera = "cam_b";
    for (int l = 0; l < kLandmarks; ++l) c.landmarks.push_back("m" + std::to_string(l));
    c.fps = kFps;
    c.resize_missing(kFrames);
    for (Eigen::Index f = 0; f < kFrames; ++f)
      for (Eigen::Index l = 0; l < kLandmarks; ++l) {
        const double t = static_cast<double>(f) / kFps, w = 0.3 + 0.05 * static_cast<double>(l);
        c.uv_px(f, 2 * l) = 960.0 + 400.0 * std::sin(w * t) + 50.0 * std::sin(7.1 * w * t + 1.0);
        c.uv_px(f, 2 * l + 1) = 540.0 + 300.0 * std::cos(0.8 * w * t) + 30.0 * std::sin(5.3 * w * t);
      }
    return c;
  }();
  return p;
}

kinelab_sync::TimeBase base() {
  const auto& c = camera();
  return kinelab_sync::time_base_for(kinelab_sync::row_time_s(c, kSync, 0.0),
                                     kinelab_sync::row_time_s(c, kSync, static_cast<double>(kFrames - 1)), kRate);
}

void BM_Resample(benchmark::State& state) {
  const auto b = base();
  for (auto _ : state) {
    kinelab_sync::ResampleReport report;
    const auto out = kinelab_sync::resample(camera(), kSync, b, 10, static_cast<unsigned>(state.range(0)), report);
    benchmark::DoNotOptimize(out.uv_px.data());
  }
  state.counters["samples"] = static_cast<double>(b.samples() * kLandmarks);
}

using kinelab::bench::RecordingReporter;


}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("kinelab/resample/threads", BM_Resample)
      ->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
  benchmark::Initialize(&argc, argv);
  RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  // Hand the data and kinelab's result to the scipy peer.
  const auto b = base();
  kinelab_sync::ResampleReport report;
  const auto out = kinelab_sync::resample(camera(), kSync, b, 10, 1, report);
  const auto file = std::filesystem::temp_directory_path() / "kinelab_bench_io_sync.bin";
  {
    std::ofstream os(file, std::ios::binary);
    const double header[7] = {static_cast<double>(kFrames), 2.0 * kLandmarks, kFps, kSync, kRate,
                              static_cast<double>(b.samples()), static_cast<double>(b.first_k)};
    os.write(reinterpret_cast<const char*>(header), sizeof header);
    os.write(reinterpret_cast<const char*>(camera().uv_px.data()),
             static_cast<std::streamsize>(camera().uv_px.size() * sizeof(double)));
    os.write(reinterpret_cast<const char*>(out.uv_px.data()), static_cast<std::streamsize>(out.uv_px.size() * sizeof(double)));
  }
  const std::string cmd = std::string(KINELAB_BENCH_PYTHON) + " " + KINELAB_BENCH_SCIPY_SCRIPT + " " + file.string();
  const std::string text = kinelab::bench::run_peer(cmd);
  std::filesystem::remove(file);
  const double k1 = RecordingReporter::find(reporter.cpu, "kinelab/resample/threads/1/");
  const double w1 = RecordingReporter::find(reporter.real, "kinelab/resample/threads/1/");
  const double w2 = RecordingReporter::find(reporter.real, "kinelab/resample/threads/2/");
  const double s = kinelab::bench::peer_field(text, "seconds"), diff = kinelab::bench::peer_field(text, "max_diff");
  std::printf("\nRate unification, 30 landmarks x 20000 frames at 75 fps -> %lld samples at 150 Hz\n",
              static_cast<long long>(b.samples()));
  std::printf("kinelab 1 thread: %.4f s CPU (%.4f s wall), 2 threads: %.4f s wall; scipy CubicSpline: %.4f s CPU; "
              "x scipy (CPU, 1 thread) %.1f; max |scipy - kinelab| %.1e px\n",
              k1, w1, w2, s, s / k1, diff);
  if (std::isnan(s)) std::printf("scipy script output: %s\n", text.c_str());
  benchmark::Shutdown();
  return 0;
}
