// Triangulation of 2, 4, 8 and 16 cameras × 1e6 point-frames (33 334 frames × 30 landmarks):
//  - kinelab: dlt::triangulate_tracks over the cameras' contiguous frame arrays, RMS
//    reprojection residual and cameras used computed, on 1 and on all hardware threads (the
//    dense SIMD kernel; which instruction set is printed, and KINELAB_TRIANGULATION_KERNEL
//    picks a narrower one);
//  - OpenCV: cv::triangulatePoints for 2 cameras (its only multi-point triangulation; input
//    pre-packed into 2×N matrices outside the timing, no residuals, no dehomogenisation), and
//    for 4, 8 and 16 cameras, which OpenCV's core has no function for, the N-view DLT that
//    cv::sfm::triangulatePoints uses: per point cv::SVD::solveZ of the 2C×4 system;
//  - numpy: triangulate_numpy.py (vectorised normal equations, batched 3×3 solve, residuals)
//    on the same data, written to a temporary file and timed by the script itself.
// Prints each time and the throughput ratios at the end. Timings are not asserted anywhere.
#include <benchmark/benchmark.h>

#include "support/peer_run.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Geometry>
#include <kinelab/data/points3d.hpp>
#include <kinelab/math/dlt.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "math/triangulation_kernel.hpp"  // which kernel ran (internal to the toolkit)

namespace {

namespace dlt = kinelab::dlt;
constexpr Eigen::Index kFrames = 33334;
constexpr Eigen::Index kLandmarks = 30;
constexpr Eigen::Index kPoints = kFrames * kLandmarks;  // 1 000 020 point-frames

struct Dataset {
  int cams = 0;
  std::vector<dlt::Coefficients> dlt;
  std::vector<dlt::TriangulationCamera> tc;
  std::vector<kinelab::FrameMatrix> uv;  // per camera: frames × (2·landmarks)
  std::vector<dlt::TrackView> views;
  kinelab::Points3D out;
  Eigen::Matrix3Xd truth;
};

dlt::Coefficients camera_coefficients(const Eigen::Vector3d& position, double f_px) {
  const Eigen::Vector3d target(0.0, 1.0, 0.0);
  const Eigen::Vector3d z = (target - position).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitY()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d r, k;
  r << x.transpose(), y.transpose(), z.transpose();
  k << f_px, 0, 960, 0, f_px, 540, 0, 0, 1;
  Eigen::Matrix<double, 3, 4> p;
  p.leftCols<3>() = k * r;
  p.col(3) = -k * r * position;
  return dlt::coefficients_from_projection(p);
}

Dataset& dataset(int cams) {
  static std::map<int, std::unique_ptr<Dataset>> cache;
  auto& slot = cache[cams];
  if (slot) return *slot;
  slot = std::make_unique<Dataset>();
  Dataset& d = *slot;
  d.cams = cams;
  std::mt19937 rng(1000 + static_cast<unsigned>(cams));
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.5);
  for (int c = 0; c < cams; ++c) {
    // Around the volume, at most 90° apart (2 cameras facing each other would triangulate
    // points on the line between them badly).
    const double a = 0.3 + c * std::min(6.2831853 / cams, 1.5707963);
    const double radius = 6.0 + 3.0 * (c % 3) / 2.0;
    d.dlt.push_back(camera_coefficients({radius * std::cos(a), 1.0 + (c % 4) * 0.6, radius * std::sin(a)},
                                        1300.0 + 100.0 * (c % 5)));
    kinelab::CameraCalibration cal;
    cal.dlt = d.dlt.back();
    d.tc.push_back(dlt::make_triangulation_camera(cal));
  }
  d.truth.resize(3, kPoints);
  for (Eigen::Index i = 0; i < kPoints; ++i) d.truth.col(i) = Eigen::Vector3d(unit(rng), 1.0 + unit(rng), unit(rng));
  d.uv.resize(static_cast<std::size_t>(cams));
  d.views.resize(static_cast<std::size_t>(cams));
  for (int c = 0; c < cams; ++c) {
    auto& m = d.uv[static_cast<std::size_t>(c)];
    m.resize(kFrames, 2 * kLandmarks);
    for (Eigen::Index f = 0; f < kFrames; ++f)
      for (Eigen::Index l = 0; l < kLandmarks; ++l) {
        const Eigen::Vector2d p =
            dlt::project_ideal(d.dlt[static_cast<std::size_t>(c)], d.truth.col(f * kLandmarks + l));
        m(f, 2 * l) = p.x() + noise(rng);
        m(f, 2 * l + 1) = p.y() + noise(rng);
      }
    auto& v = d.views[static_cast<std::size_t>(c)];
    v.uv_px = m.data();
    v.row_stride = m.cols();
    for (Eigen::Index l = 0; l < kLandmarks; ++l) v.u_column.push_back(2 * l);
  }
  for (Eigen::Index l = 0; l < kLandmarks; ++l) d.out.landmarks.push_back("p" + std::to_string(l));
  d.out.resize_missing(kFrames);
  return d;
}

void BM_Kinelab(benchmark::State& state) {
  Dataset& d = dataset(static_cast<int>(state.range(0)));
  const auto threads = static_cast<unsigned>(state.range(1));
  for (auto _ : state) {
    dlt::triangulate_tracks(d.tc, d.views, {}, {}, threads, d.out);
    benchmark::DoNotOptimize(d.out.xyz_m.data());
  }
  state.SetItemsProcessed(state.iterations() * kPoints);
}

cv::Mat projection_cv(const dlt::Coefficients& L) {
  const Eigen::Matrix<double, 3, 4> p = dlt::projection_matrix(L);
  cv::Mat m(3, 4, CV_64F);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) m.at<double>(i, j) = p(i, j);
  return m;
}

void BM_OpenCvTriangulatePoints(benchmark::State& state) {
  Dataset& d = dataset(2);
  const cv::Mat p0 = projection_cv(d.dlt[0]), p1 = projection_cv(d.dlt[1]);
  cv::Mat x0(2, static_cast<int>(kPoints), CV_64F), x1(2, static_cast<int>(kPoints), CV_64F), x4;
  for (Eigen::Index i = 0; i < kPoints; ++i) {
    const Eigen::Index f = i / kLandmarks, l = i % kLandmarks;
    x0.at<double>(0, static_cast<int>(i)) = d.uv[0](f, 2 * l);
    x0.at<double>(1, static_cast<int>(i)) = d.uv[0](f, 2 * l + 1);
    x1.at<double>(0, static_cast<int>(i)) = d.uv[1](f, 2 * l);
    x1.at<double>(1, static_cast<int>(i)) = d.uv[1](f, 2 * l + 1);
  }
  for (auto _ : state) {
    cv::triangulatePoints(p0, p1, x0, x1, x4);
    benchmark::DoNotOptimize(x4.data);
  }
  state.SetItemsProcessed(state.iterations() * kPoints);
}

void BM_OpenCvSvdPerPoint(benchmark::State& state) {
  Dataset& d = dataset(static_cast<int>(state.range(0)));
  std::vector<cv::Mat> p;
  for (const auto& L : d.dlt) p.push_back(projection_cv(L));
  cv::Mat a(2 * d.cams, 4, CV_64F), x;
  double sink = 0.0;
  for (auto _ : state) {
    for (Eigen::Index i = 0; i < kPoints; ++i) {
      const Eigen::Index f = i / kLandmarks, l = i % kLandmarks;
      for (int c = 0; c < d.cams; ++c) {
        const auto& m = d.uv[static_cast<std::size_t>(c)];
        const double u = m(f, 2 * l), v = m(f, 2 * l + 1);
        for (int j = 0; j < 4; ++j) {
          a.at<double>(2 * c, j) =
              u * p[static_cast<std::size_t>(c)].at<double>(2, j) - p[static_cast<std::size_t>(c)].at<double>(0, j);
          a.at<double>(2 * c + 1, j) =
              v * p[static_cast<std::size_t>(c)].at<double>(2, j) - p[static_cast<std::size_t>(c)].at<double>(1, j);
        }
      }
      cv::SVD::solveZ(a, x);
      sink += x.at<double>(0) / x.at<double>(3);
    }
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations() * kPoints);
}

/// Wall and process-CPU seconds per iteration of every benchmark run, by registered name.
class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      // Repeated benchmarks: keep the median of the repetitions; others: their one run.
      const bool aggregate = r.run_type == Run::RT_Aggregate;
      if (aggregate ? r.aggregate_name != "median" : r.repetitions > 1) continue;
      // Per-iteration times in the run's unit (for the median: the median of them).
      wall[r.run_name.function_name] = r.GetAdjustedRealTime() * time_unit_seconds(r);
      cpu[r.run_name.function_name] = r.GetAdjustedCPUTime() * time_unit_seconds(r);
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> wall, cpu;

 private:
  static double time_unit_seconds(const Run& r) { return 1.0 / benchmark::GetTimeUnitMultiplier(r.time_unit); }
};

/// Writes a dataset and kinelab's result for the numpy script; returns its output.
std::string run_numpy(int cams) {
  Dataset& d = dataset(cams);
  dlt::triangulate_tracks(d.tc, d.views, {}, {}, 1, d.out);
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("kinelab_bench_dlt_" + std::to_string(cams) + ".bin");
  {
    std::ofstream os(file, std::ios::binary);
    const double header[3] = {static_cast<double>(cams), static_cast<double>(kFrames), static_cast<double>(kLandmarks)};
    os.write(reinterpret_cast<const char*>(header), sizeof header);
    for (const auto& L : d.dlt) os.write(reinterpret_cast<const char*>(L.data()), 11 * sizeof(double));
    for (const auto& m : d.uv)
      os.write(reinterpret_cast<const char*>(m.data()), static_cast<std::streamsize>(m.size() * sizeof(double)));
    os.write(reinterpret_cast<const char*>(d.out.xyz_m.data()),
             static_cast<std::streamsize>(d.out.xyz_m.size() * sizeof(double)));
    os.write(reinterpret_cast<const char*>(d.out.residual_px.data()),
             static_cast<std::streamsize>(d.out.residual_px.size() * sizeof(double)));
  }
  const std::string cmd = std::string(KINELAB_BENCH_PYTHON) + " " + KINELAB_BENCH_NUMPY_SCRIPT + " " + file.string();
  const std::string out = kinelab::bench::run_peer(cmd);
  std::filesystem::remove(file);
  return out;
}


}  // namespace

int main(int argc, char** argv) {
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  auto name = [](int cams, const std::string& what) { return "cams:" + std::to_string(cams) + "/" + what; };
  for (int cams : {2, 4, 8, 16}) {
    for (unsigned threads : {1u, hw})
      benchmark::RegisterBenchmark(name(cams, "kinelab/threads:" + std::to_string(threads)).c_str(), BM_Kinelab)
          ->Args({cams, static_cast<long>(threads)})
          ->Unit(benchmark::kMillisecond)
          ->MinTime(0.2)
          ->Repetitions(5)
          ->UseRealTime()
          ->MeasureProcessCPUTime();
    if (cams == 2)
      // One call is ~1-2 s and varies by up to 1.5x between runs: the median of 3.
      benchmark::RegisterBenchmark(name(2, "opencv/triangulatePoints").c_str(), BM_OpenCvTriangulatePoints)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1)
          ->Repetitions(3)
          ->UseRealTime()
          ->MeasureProcessCPUTime();
    else
      benchmark::RegisterBenchmark(name(cams, "opencv/SVD::solveZ").c_str(), BM_OpenCvSvdPerPoint)
          ->Arg(cams)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1)
          ->UseRealTime()
          ->MeasureProcessCPUTime();
  }
  benchmark::Initialize(&argc, argv);
  RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  std::printf(
      "\nTriangulation of %lld point-frames (kinelab kernel: %s); kinelab computes the RMS residual and cameras "
      "used, OpenCV neither.\nwall = elapsed seconds, cpu = process CPU seconds (all threads). OpenCV for 4, 8 and 16 "
      "cameras: per-point cv::SVD::solveZ (no N-view function in OpenCV core).\n",
      static_cast<long long>(kPoints), std::string(dlt::detail::triangulation_kernel()).c_str());
  std::printf("%-5s %11s %11s %11s %11s %11s %11s | %11s %11s %11s %10s\n", "cams", "kl 1T wall", "kl 1T cpu",
              ("kl " + std::to_string(hw) + "T wall").c_str(), "cv wall", "cv cpu", "numpy wall", "xCV wall",
              "xCV 1T cpu", "xnumpy", "numpy diff");
  for (int cams : {2, 4, 8, 16}) {
    const std::string k1 = name(cams, "kinelab/threads:1"), kn = name(cams, "kinelab/threads:" + std::to_string(hw));
    const std::string cv = cams == 2 ? name(2, "opencv/triangulatePoints") : name(cams, "opencv/SVD::solveZ");
    const std::string np_out = run_numpy(cams);
    const double np = kinelab::bench::peer_field(np_out, "seconds");
    std::printf("%-5d %11.4f %11.4f %11.4f %11.4f %11.4f %11.4f | %11.1f %11.1f %11.1f %10.1e\n", cams,
                reporter.wall[k1], reporter.cpu[k1], reporter.wall[kn], reporter.wall[cv], reporter.cpu[cv], np,
                reporter.wall[cv] / reporter.wall[kn], reporter.cpu[cv] / reporter.cpu[k1], np / reporter.wall[kn],
                kinelab::bench::peer_field(np_out, "max_diff_m"));
    if (std::isnan(np)) std::printf("  numpy script output: %s\n", np_out.c_str());
  }
  std::printf(
      "xCV wall: OpenCV wall time / kinelab wall time on %u threads (throughput ratio); xCV 1T cpu: the same "
      "in CPU time, kinelab on 1 thread (insensitive to other load on the machine); xnumpy: numpy wall / "
      "kinelab %u-thread wall; numpy diff: max |numpy - kinelab| (m) on the same data\n",
      hw, hw);
  benchmark::Shutdown();
  return 0;
}
