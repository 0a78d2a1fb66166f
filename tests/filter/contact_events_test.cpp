// events.detect's rule on synthetic foot trajectories with known takeoff and touchdown times.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <kinelab/math/butterworth.hpp>

#include "contact_events.hpp"

namespace {

using kinelab_events::ContactResult;
using kinelab_events::ContactRule;
using kinelab_events::detect_contact_changes;

constexpr double kG = 9.81;

// A toe marker resting at 0.02 m during stance and flying ballistically with take-off speed
// v0 from each takeoff time; lands when it is back at 0.02 m (flight time 2 v0 / g).
struct Stride {
  double takeoff_s;
  double v0_mps;
  double touchdown_s() const { return takeoff_s + 2.0 * v0_mps / kG; }
};

Eigen::VectorXd foot_height(const std::vector<Stride>& strides, double fps, Eigen::Index frames) {
  Eigen::VectorXd h = Eigen::VectorXd::Constant(frames, 0.02);
  for (Eigen::Index f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / fps;
    for (const Stride& s : strides)
      if (t > s.takeoff_s && t < s.touchdown_s()) {
        const double u = t - s.takeoff_s;
        h[f] = 0.02 + s.v0_mps * u - 0.5 * kG * u * u;
      }
  }
  return h;
}

// Checks takeoffs and touchdowns alternate and each is within `tolerance_s` (default one
// frame) of the truth.
void expect_events(const ContactResult& r, const std::vector<Stride>& strides, double fps, double tolerance_s = -1.0) {
  if (tolerance_s < 0.0) tolerance_s = 1.0 / fps;  // within one frame
  ASSERT_EQ(r.changes.size(), 2 * strides.size());
  for (std::size_t k = 0; k < strides.size(); ++k) {
    const auto& up = r.changes[2 * k];
    const auto& down = r.changes[2 * k + 1];
    EXPECT_TRUE(up.takeoff);
    EXPECT_FALSE(down.takeoff);
    const double t_up = static_cast<double>(up.frame) / fps, t_down = static_cast<double>(down.frame) / fps;
    std::printf("[ events ] takeoff %.4f s (true %.4f), touchdown %.4f s (true %.4f)\n", t_up, strides[k].takeoff_s,
                t_down, strides[k].touchdown_s());
    EXPECT_LE(std::abs(t_up - strides[k].takeoff_s), tolerance_s);
    EXPECT_LE(std::abs(t_down - strides[k].touchdown_s()), tolerance_s);
  }
}

TEST(FilterEventsDetect, FindsTakeoffsAndTouchdownsOfCleanTrajectories) {
  const std::vector<Stride> strides{{0.2031, 2.5}, {1.1007, 1.8}, {1.9503, 3.0}};
  for (double fps : {100.0, 250.0}) {
    SCOPED_TRACE(fps);
    const Eigen::VectorXd h = foot_height(strides, fps, static_cast<Eigen::Index>(2.8 * fps));
    const ContactResult r = detect_contact_changes(h, fps, ContactRule{0.05, 0.5, 0.0, 3});
    expect_events(r, strides, fps);
  }
}

// How far a zero-lag low-pass at `cutoff_hz` moves the instant a velocity step of size v0
// crosses `threshold` (from 0 up, or from v0 down by symmetry): the time from the step to
// where the filtered unit step reaches threshold / v0, computed at 10 kHz.
double filter_blur_s(double cutoff_hz, double threshold_mps, double v0_mps) {
  const double fs = 10000.0;
  Eigen::VectorXd step(20000);
  for (Eigen::Index i = 0; i < step.size(); ++i) step[i] = i < 10000 ? 0.0 : 1.0;
  const Eigen::VectorXd y =
      kinelab::math::filtfilt(kinelab::math::design_zero_lag_butterworth(4, cutoff_hz, fs), step);
  Eigen::Index i = 0;
  while (y[i] < threshold_mps / v0_mps) ++i;
  return (10000.0 - static_cast<double>(i)) / fs;
}

TEST(FilterEventsDetect, FindsThemOnNoisyFilteredTrajectories) {
  // 1 mm noise, then the recommended conditioning (zero-lag Butterworth, 4th order, 20 Hz).
  // The filter rounds the trajectory's corners, so the velocity crosses the threshold
  // earlier at takeoff and later at touchdown by the filter's blur (~5-6 ms here, computed
  // from its step response); the tolerance is one frame plus that blur.
  const std::vector<Stride> strides{{0.3013, 2.2}, {1.2507, 2.6}};
  for (double fps : {100.0, 200.0}) {
    SCOPED_TRACE(fps);
    Eigen::VectorXd h = foot_height(strides, fps, static_cast<Eigen::Index>(2.2 * fps));
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.001);
    for (Eigen::Index f = 0; f < h.size(); ++f) h[f] += noise(rng);
    const auto design = kinelab::math::design_zero_lag_butterworth(4, 20.0, fps);
    const Eigen::VectorXd smooth = kinelab::math::filtfilt(design, h);
    const ContactResult r = detect_contact_changes(smooth, fps, ContactRule{0.05, 0.5, 0.0, 3});
    const double blur_s = filter_blur_s(20.0, 0.5, 2.2);  // the slower of the two strides
    std::printf("[ events ] %g fps: tolerance %.4f s = 1 frame + filter blur %.4f s\n", fps, 1.0 / fps + blur_s, blur_s);
    expect_events(r, strides, fps, 1.0 / fps + blur_s);
  }
}

TEST(FilterEventsDetect, ShortBlipsAreAbsorbed) {
  const double fps = 100.0;
  const std::vector<Stride> strides{{0.5, 2.0}};
  Eigen::VectorXd h = foot_height(strides, fps, 150);
  h[20] = 0.2;  // one bad frame in stance
  const ContactResult r = detect_contact_changes(h, fps, ContactRule{0.05, 0.5, 0.0, 3});
  expect_events(r, strides, fps);
  // Without absorption the blip (and the velocity spike around it) is a flight phase.
  const ContactResult raw = detect_contact_changes(h, fps, ContactRule{0.05, 0.5, 0.0, 1});
  EXPECT_EQ(raw.changes.size(), 4u);
}

TEST(FilterEventsDetect, ChangesInsideGapsAreNotReported) {
  const double fps = 100.0;
  const std::vector<Stride> strides{{0.5, 2.0}};  // touchdown at 0.9077 s
  Eigen::VectorXd h = foot_height(strides, fps, 150);
  for (Eigen::Index f = 85; f < 95; ++f) h[f] = std::nan("");  // hides the touchdown
  const ContactResult r = detect_contact_changes(h, fps, ContactRule{0.05, 0.5, 0.0, 3});
  ASSERT_EQ(r.changes.size(), 1u);
  EXPECT_TRUE(r.changes[0].takeoff);
  EXPECT_EQ(r.changes_across_gaps, 1);
  for (Eigen::Index f = 85; f < 95; ++f) EXPECT_EQ(r.state[static_cast<std::size_t>(f)], -1);
}

TEST(FilterEventsDetect, HeightIsMeasuredFromTheGround) {
  const double fps = 100.0;
  const std::vector<Stride> strides{{0.5, 2.0}};
  Eigen::VectorXd h = foot_height(strides, fps, 150);
  h.array() += 1.0;  // the floor is at 1 m in this lab frame
  EXPECT_TRUE(detect_contact_changes(h, fps, ContactRule{0.05, 0.5, 0.0, 3}).changes.empty());
  expect_events(detect_contact_changes(h, fps, ContactRule{0.05, 0.5, 1.0, 3}), strides, fps);
}

}  // namespace
