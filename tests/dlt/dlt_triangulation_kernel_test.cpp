// The dense SIMD triangulation kernel (sdk/src/math/dlt_triangulation_dense.cpp), which
// triangulate_tracks uses when every camera is an 11-parameter one and holds the output's
// landmarks in order: it must give every point the bits triangulate_point gives it (the
// general kernel), on any thread split, for unrolled (2-4) and runtime (5, 6) camera counts,
// with missing observations, weights and camera dropping. ctest runs this binary once per
// kernel (KINELAB_TRIANGULATION_KERNEL = auto, avx512, avx2, baseline), so each instruction
// set is compared with the general kernel, and hence with the others, on this machine. The
// kernel switch is not public API: this test reaches it through the toolkit's internal header.
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <kinelab/error.hpp>
#include <kinelab/math/dlt.hpp>

#include "math/triangulation_kernel.hpp"  // internal to the toolkit (sdk/src, this test's include path only)
#include "synthetic_cameras.hpp"

namespace kinelab::test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// `cams` cameras around the volume (the four of four_cameras(), then more on a circle).
std::vector<SyntheticCamera> cameras(int cams) {
  auto out = four_cameras();
  out.resize(std::min<std::size_t>(out.size(), static_cast<std::size_t>(cams)));
  for (int c = 4; c < cams; ++c) {
    const double a = 0.4 + 1.1 * c;
    out.push_back(make_camera({7.5 * std::cos(a), 1.5 + 0.3 * c, 7.5 * std::sin(a)}, {0.0, 1.0, 0.0}, 1500.0));
  }
  return out;
}

struct Capture {
  std::vector<FrameMatrix> uv;  // per camera: frames × (2 · landmarks), dense
  std::vector<dlt::TrackView> views;
};

/// Noisy observations of random points; per camera a fraction `missing` of them NaN and a
/// fraction `outliers` off by 40 px (so that max_residual_px drops cameras).
Capture observe(const std::vector<SyntheticCamera>& cams, Eigen::Index frames, Eigen::Index landmarks, double missing,
                double outliers, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Matrix3Xd x = random_points(static_cast<int>(frames * landmarks), seed + 1);
  Capture cap;
  for (const auto& cam : cams) {
    const Eigen::Matrix2Xd uv = project_all(cam, x, false, 0.5, &rng);
    FrameMatrix m(frames, 2 * landmarks);
    for (Eigen::Index p = 0; p < frames * landmarks; ++p) {
      const Eigen::Index f = p / landmarks, l = p % landmarks;
      const double r = unit(rng);
      const double off = r < outliers ? 40.0 : 0.0;
      m(f, 2 * l) = r > 1.0 - missing ? kNaN : uv(0, p) + off;
      m(f, 2 * l + 1) = uv(1, p);
    }
    cap.uv.push_back(std::move(m));
  }
  for (const auto& m : cap.uv) {
    dlt::TrackView v;
    v.uv_px = m.data();
    v.row_stride = m.cols();
    for (Eigen::Index l = 0; l < landmarks; ++l) v.u_column.push_back(2 * l);
    cap.views.push_back(v);
  }
  return cap;
}

dlt::TriangulationOptions options(int min_cameras, double max_residual_px) {
  dlt::TriangulationOptions o;
  o.min_cameras = min_cameras;
  o.max_residual_px = max_residual_px;
  return o;
}

struct Case {
  int cams;
  bool weighted;
  double max_residual_px;
};

void PrintTo(const Case& k, std::ostream* os) {
  *os << k.cams << " cameras" << (k.weighted ? ", weighted" : "") << ", max_residual_px " << k.max_residual_px;
}

class DenseKernel : public ::testing::TestWithParam<Case> {};

TEST_P(DenseKernel, GivesEveryPointTheBitsOfTriangulatePoint) {
  const Case k = GetParam();
  const auto cams = cameras(k.cams);
  std::vector<dlt::TriangulationCamera> tc;
  for (const auto& c : cams) tc.push_back(dlt::make_triangulation_camera(c.calibration("c")));
  // 7 landmarks: blocks of 4 and 8 points straddle frames. 10 001 frames: 70 007 points, more
  // than the 65 536 from which a range is written by non-temporal stores, and not a
  // multiple of 8 (a tail of single points).
  const Eigen::Index frames = 10001, landmarks = 7;
  const Capture cap = observe(cams, frames, landmarks, 0.05, 0.02, 900 + static_cast<std::uint32_t>(k.cams));
  std::vector<double> weights;
  if (k.weighted)
    for (int c = 0; c < k.cams; ++c) weights.push_back(0.5 + 0.37 * c);
  const auto opt = options(2, k.max_residual_px);
  Points3D one, two;
  for (Points3D* p : {&one, &two}) {
    for (Eigen::Index l = 0; l < landmarks; ++l) p->landmarks.push_back("p" + std::to_string(l));
    p->resize_missing(frames);
    // Garbage in every cell: triangulate_tracks must set each one (missing points included).
    p->xyz_m.setConstant(12345.0);
    p->residual_px.setConstant(-1.0);
    p->cameras_used.setConstant(77);
  }
  dlt::triangulate_tracks(tc, cap.views, weights, opt, 1, one);
  dlt::triangulate_tracks(tc, cap.views, weights, opt, 2, two);

  Eigen::Index solved = 0, dropped = 0, missing = 0;
  for (Eigen::Index f = 0; f < frames; ++f)
    for (Eigen::Index l = 0; l < landmarks; ++l) {
      std::vector<double> point;
      int seen = 0;
      for (const auto& m : cap.uv) {
        point.push_back(m(f, 2 * l));
        point.push_back(m(f, 2 * l + 1));
        seen += std::isnan(m(f, 2 * l)) ? 0 : 1;
      }
      const auto r = dlt::triangulate_point(tc, point, weights, opt);
      ASSERT_EQ(one.cameras_used(f, l), r.cameras_used) << "frame " << f << " landmark " << l;
      if (r.cameras_used == 0) {
        ++missing;
        ASSERT_TRUE(one.xyz_m.row(f).segment(3 * l, 3).array().isNaN().all());
        ASSERT_TRUE(std::isnan(one.residual_px(f, l)));
        continue;
      }
      ++solved;
      dropped += r.cameras_used < seen ? 1 : 0;
      // The same arithmetic: equal bits, not merely close values.
      ASSERT_EQ(one.at(f, l), r.xyz) << "frame " << f << " landmark " << l;
      ASSERT_EQ(one.residual_px(f, l), r.residual_px) << "frame " << f << " landmark " << l;
    }
  std::printf("%d cameras (%s kernel)%s, max_residual %.1f px: %lld solved, %lld with a camera dropped, %lld missing\n",
              k.cams, std::string(dlt::detail::triangulation_kernel()).c_str(), k.weighted ? ", weighted" : "",
              k.max_residual_px, static_cast<long long>(solved), static_cast<long long>(dropped),
              static_cast<long long>(missing));
  // The data must exercise what it is meant to: most points solved, some missing (5% NaN per
  // camera: with 2 cameras ~10% of points lack one), and with a finite limit and 3+ cameras
  // drops (2% outliers of 40 px per camera).
  EXPECT_GT(solved, frames * landmarks * 8 / 10);
  if (k.cams == 2) {
    EXPECT_GT(missing, frames * landmarks / 20);
  }
  if (k.cams >= 3 && k.max_residual_px < 1e9) {
    EXPECT_GT(dropped, frames * landmarks / 100);
  }
  // Thread splits do not change a bit.
  EXPECT_TRUE(
      (one.xyz_m.array() == two.xyz_m.array() || (one.xyz_m.array().isNaN() && two.xyz_m.array().isNaN())).all());
  EXPECT_TRUE((one.residual_px.array() == two.residual_px.array() ||
               (one.residual_px.array().isNaN() && two.residual_px.array().isNaN()))
                  .all());
  EXPECT_EQ(one.cameras_used, two.cameras_used);
  // The overload that returns a new Points3D (sized without a fill, as reconstruct.dlt uses
  // it) gives the same bits too.
  const Points3D fresh = dlt::triangulate_tracks(tc, cap.views, weights, opt, 2, one.landmarks, frames);
  ASSERT_EQ(fresh.landmarks, one.landmarks);
  ASSERT_EQ(fresh.frames(), frames);
  EXPECT_TRUE(
      (fresh.xyz_m.array() == one.xyz_m.array() || (fresh.xyz_m.array().isNaN() && one.xyz_m.array().isNaN())).all());
  EXPECT_TRUE((fresh.residual_px.array() == one.residual_px.array() ||
               (fresh.residual_px.array().isNaN() && one.residual_px.array().isNaN()))
                  .all());
  EXPECT_EQ(fresh.cameras_used, one.cameras_used);
}

constexpr double kNoLimit = std::numeric_limits<double>::infinity();
INSTANTIATE_TEST_SUITE_P(Cameras, DenseKernel,
                         ::testing::Values(Case{2, false, kNoLimit}, Case{2, true, kNoLimit}, Case{3, false, 1.5},
                                           Case{4, true, 1.5}, Case{5, false, 1.5}, Case{6, true, kNoLimit}),
                         [](const auto& info) {
                           return std::to_string(info.param.cams) + "cams" + (info.param.weighted ? "Weighted" : "") +
                                  (info.param.max_residual_px < 1e9 ? "Dropping" : "");
                         });

TEST(DltKernelChoice, HonoursKinelabTriangulationKernel) {
  const char* env = std::getenv("KINELAB_TRIANGULATION_KERNEL");
  const std::string want = env ? env : "";
  __builtin_cpu_init();
  const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
  const bool avx2 = __builtin_cpu_supports("avx2");
  if (want.empty() || want == "auto") {
    EXPECT_EQ(dlt::detail::triangulation_kernel(), avx512 ? "avx512" : avx2 ? "avx2" : "baseline");
  } else if (want == "avx512" || want == "avx2" || want == "baseline") {
    if ((want == "avx512" && !avx512) || (want == "avx2" && !avx2))
      GTEST_SKIP() << "this CPU has no " << want << "; the kernel falls back to " << dlt::detail::triangulation_kernel();
    EXPECT_EQ(dlt::detail::triangulation_kernel(), want);
  } else {
    // An unknown name is refused, by triangulation_kernel() and by triangulate_tracks.
    try {
      dlt::detail::triangulation_kernel();
      FAIL() << "no refusal for KINELAB_TRIANGULATION_KERNEL=" << want;
    } catch (const DataError& e) {
      EXPECT_EQ(std::string(e.what()), "KINELAB_TRIANGULATION_KERNEL=" + want +
                                           " is not a triangulation kernel; use auto, avx512, avx2 or baseline (or "
                                           "unset it)");
    }
    const auto cams = cameras(2);
    std::vector<dlt::TriangulationCamera> tc;
    for (const auto& c : cams) tc.push_back(dlt::make_triangulation_camera(c.calibration("c")));
    const Capture cap = observe(cams, 4, 2, 0.0, 0.0, 5);
    Points3D out;
    out.landmarks = {"a", "b"};
    out.resize_missing(4);
    EXPECT_THROW(dlt::triangulate_tracks(tc, cap.views, {}, options(2, kNoLimit), 1, out), DataError);
  }
}

}  // namespace
}  // namespace kinelab::test
