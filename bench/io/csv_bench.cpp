// CSV throughput: input.points2d's reader on two cameras' files (40 000 + 20 000 frames x
// 30 landmarks = 1.8 M image points, like the end-to-end capture) and export.csv's writer
// on 40 000 frames x 30 landmarks = 1.2 M 3D points with residuals; numpy's loadtxt and
// savetxt do the same in csv_numpy.py, run from here, and the ratios are printed.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>

#include <benchmark/benchmark.h>

#include "support/peer_run.hpp"

#include <kinelab/io/csv_table.hpp>
#include <kinelab/io/points3d_csv.hpp>

#include "points2d_csv_reader.hpp"

namespace {

constexpr int kLandmarks = 30;
constexpr Eigen::Index kFrames3d = 40000;

std::filesystem::path work_dir() {
  static const auto dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("kinelab_bench_io_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

/// frame,<l>_x,<l>_y,... with %.3f pixels and ~2 % NaN cells, as digitizing tools write.
std::filesystem::path camera_file(const std::string& name, int frames, unsigned seed) {
  const auto file = work_dir() / (name + ".csv");
  if (std::filesystem::exists(file)) return file;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1920.0), v(0.0, 1080.0), miss(0.0, 1.0);
  std::string text = "frame";
  for (int l = 0; l < kLandmarks; ++l) text += ",m" + std::to_string(l) + "_x,m" + std::to_string(l) + "_y";
  text += "\n";
  char cell[64];
  for (int f = 0; f < frames; ++f) {
    text += std::to_string(f);
    for (int l = 0; l < kLandmarks; ++l) {
      if (miss(rng) < 0.02) {
        text += ",NaN,NaN";
        continue;
      }
      std::snprintf(cell, sizeof cell, ",%.3f,%.3f", u(rng), v(rng));
      text += cell;
    }
    text += "\n";
  }
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

const kinelab::Points3D& points3d() {
  static const kinelab::Points3D p = [] {
    kinelab::Points3D q;
    for (int l = 0; l < kLandmarks; ++l) q.landmarks.push_back("m" + std::to_string(l));
    q.fps = 150.0;
    q.first_frame = -321;
    q.t0_s = -321.0 / 150.0;
    q.resize_missing(kFrames3d);
    std::mt19937 rng(5);
    std::normal_distribution<double> n(0.0, 0.7);
    std::uniform_real_distribution<double> miss(0.0, 1.0);
    for (Eigen::Index f = 0; f < kFrames3d; ++f)
      for (Eigen::Index l = 0; l < kLandmarks; ++l) {
        if (miss(rng) < 0.01) continue;
        q.at(f, l) = Eigen::Vector3d(n(rng), 1.0 + n(rng), n(rng));  // full-precision doubles: the worst case
        q.residual_px(f, l) = std::fabs(n(rng));
        q.cameras_used(f, l) = 2;
      }
    return q;
  }();
  return p;
}

void BM_ReadPoints2d(benchmark::State& state) {
  const auto a = camera_file("cam_a", 40000, 1);
  const auto b = camera_file("cam_b", 20000, 2);
  kinelab_points2d::ReadOptions options;
  options.camera = "cam";
  options.fps = 150.0;
  kinelab::io::CsvReadOptions csv;
  csv.threads = static_cast<unsigned>(state.range(0));
  std::int64_t points = 0;
  for (auto _ : state) {
    kinelab_points2d::ReadReport report;
    const auto pa = kinelab_points2d::read_points2d(kinelab::io::read_csv(a, csv), options, report);
    const auto pb = kinelab_points2d::read_points2d(kinelab::io::read_csv(b, csv), options, report);
    benchmark::DoNotOptimize(pa.uv_px.data());
    benchmark::DoNotOptimize(pb.uv_px.data());
    points = (pa.frames() + pb.frames()) * kLandmarks;
  }
  state.counters["points"] = static_cast<double>(points);
  state.SetBytesProcessed(state.iterations() *
                          static_cast<std::int64_t>(std::filesystem::file_size(a) + std::filesystem::file_size(b)));
}

void BM_WritePoints3d(benchmark::State& state) {
  const auto& p = points3d();
  const auto threads = static_cast<unsigned>(state.range(0));
  for (auto _ : state) {
    {
      std::ofstream out(work_dir() / "points3d.csv", std::ios::binary);
      kinelab::io::write_points3d_csv(out, p, threads);
    }
    {
      std::ofstream out(work_dir() / "points3d_residuals.csv", std::ios::binary);
      kinelab::io::write_residuals_csv(out, p, threads);
    }
  }
  state.counters["points"] = static_cast<double>(p.frames() * kLandmarks);
}

using kinelab::bench::RecordingReporter;


}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("kinelab/read_points2d/1.8M/threads", BM_ReadPoints2d)
      ->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
  benchmark::RegisterBenchmark("kinelab/write_points3d/1.2M/threads", BM_WritePoints3d)
      ->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
  benchmark::Initialize(&argc, argv);
  RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  const auto a = camera_file("cam_a", 40000, 1), b = camera_file("cam_b", 20000, 2);
  const std::string cmd = std::string(KINELAB_BENCH_PYTHON) + " " + KINELAB_BENCH_NUMPY_SCRIPT + " " + a.string() +
                          " " + b.string() + " " + std::to_string(kFrames3d) + " " + std::to_string(kLandmarks) + " " +
                          work_dir().string();
  const std::string out = kinelab::bench::run_peer(cmd);
  const double kr = reporter.real_s("kinelab/read_points2d/1.8M/threads/1/"), kw = reporter.real_s("kinelab/write_points3d/1.2M/threads/1/");
  const double kcr = reporter.cpu_s("kinelab/read_points2d/1.8M/threads/1/"), kcw = reporter.cpu_s("kinelab/write_points3d/1.2M/threads/1/");
  const double nr = kinelab::bench::peer_field(out, "seconds_read"), nw = kinelab::bench::peer_field(out, "seconds_write");
  const double ncr = kinelab::bench::peer_field(out, "cpu_read"), ncw = kinelab::bench::peer_field(out, "cpu_write");
  std::printf("\nCSV I/O, one thread, files in %s (wall s | CPU s; x numpy = numpy time / kinelab time)\n",
              work_dir().c_str());
  std::printf("%-44s %9s %9s %8s | %9s %9s %8s\n", "", "kinelab", "numpy", "x numpy", "kinelab", "numpy", "x numpy");
  std::printf("%-44s %9.4f %9.4f %8.1f | %9.4f %9.4f %8.1f\n", "read 2 cameras, 1.8 M image points (loadtxt)", kr, nr,
              nr / kr, kcr, ncr, ncr / kcr);
  std::printf("%-44s %9.4f %9.4f %8.1f | %9.4f %9.4f %8.1f\n", "write 1.2 M 3D points + residuals (savetxt)", kw, nw,
              nw / kw, kcw, ncw, ncw / kcw);
  std::printf("read with 2 threads: %.4f s wall (%.1f x numpy)\n", reporter.real_s("kinelab/read_points2d/1.8M/threads/2/"),
              nr / reporter.real_s("kinelab/read_points2d/1.8M/threads/2/"));
  std::printf("write with 2 threads: %.4f s wall (%.1f x numpy)\n", reporter.real_s("kinelab/write_points3d/1.2M/threads/2/"),
              nw / reporter.real_s("kinelab/write_points3d/1.2M/threads/2/"));
  if (std::isnan(nr)) std::printf("numpy script output: %s\n", out.c_str());
  std::filesystem::remove_all(work_dir());
  benchmark::Shutdown();
  return 0;
}
