// The stock stages whose work grows with the capture report progress and honour a stop
// request: sync.spline (per block of landmarks) and filter.butterworth (per landmark).
#include <cmath>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "io_fixture.hpp"
#include "support/test_support.hpp"

namespace {

using kinelab::testing::TestContext;

/// Progress fractions and texts recorded by `ctx`.
std::vector<double> fractions(const TestContext& ctx) {
  std::vector<double> out;
  for (const auto& call : ctx.progress_calls()) out.push_back(call.fraction);
  return out;
}
std::vector<std::string> texts(const TestContext& ctx) {
  std::vector<std::string> out;
  for (const auto& call : ctx.progress_calls()) out.push_back(call.text);
  return out;
}

// 2 cameras x 10 landmarks: 3 blocks of at most 4 landmarks each per camera.
kinelab::testing::PortData two_cameras() {
  kinelab::testing::PortData inputs;
  for (const std::string name : {"left", "right"}) {
    auto p = std::make_shared<kinelab::Points2D>();
    p->camera = name;
    for (int l = 0; l < 10; ++l) p->landmarks.push_back("m" + std::to_string(l));
    p->fps = 100.0;
    p->resize_missing(200);
    for (Eigen::Index r = 0; r < 200; ++r)
      for (Eigen::Index c = 0; c < 20; ++c) p->uv_px(r, c) = 100.0 + static_cast<double>(c) + std::sin(0.05 * static_cast<double>(r));
    inputs.emplace_back("points", kinelab::Data(std::shared_ptr<const kinelab::Points2D>(p)));
  }
  return inputs;
}

std::map<std::string, kinelab::Value> sync_params() {
  return {{"sync_frames", kinelab::Value(kinelab::Value::Map{{"left", kinelab::Value(10)}, {"right", kinelab::Value(12)}})}};
}

TEST(ProgressAndStop, SyncSplineReportsEveryBlockUpToOne) {
  const auto plugin = kinelab::test::stock_plugin("sync_spline");
  TestContext ctx({}, 1);  // one thread: fractions in order
  plugin.run(sync_params(), two_cameras(), ctx);
  const auto f = fractions(ctx);
  ASSERT_EQ(f.size(), 6u);  // 2 cameras x ceil(10 / 4) blocks
  for (std::size_t i = 0; i < f.size(); ++i) EXPECT_DOUBLE_EQ(f[i], static_cast<double>(i + 1) / 6.0);
  EXPECT_EQ(texts(ctx).back(), "6 of 6 landmark blocks resampled");
}

TEST(ProgressAndStop, SyncSplineStopsWhenAsked) {
  const auto plugin = kinelab::test::stock_plugin("sync_spline");
  TestContext ctx({}, 1);
  ctx.request_stop();
  try {
    plugin.run(sync_params(), two_cameras(), ctx);
    FAIL() << "sync.spline ran to the end despite the stop request";
  } catch (const kinelab::Error& e) {
    EXPECT_STREQ(e.what(), "sync.spline stopped at the user's request");
  }
  EXPECT_EQ(fractions(ctx).size(), 1u);  // it stopped after the first block
}

kinelab::testing::PortData trajectories() {
  auto p = std::make_shared<kinelab::Points3D>();
  p->landmarks = {"hip", "knee", "ankle"};
  p->fps = 100.0;
  p->resize_missing(300);
  for (Eigen::Index f = 0; f < 300; ++f)
    for (Eigen::Index l = 0; l < 3; ++l) p->at(f, l) = Eigen::Vector3d::Constant(std::sin(0.03 * static_cast<double>(f + l)));
  return {{"points", kinelab::Data(std::shared_ptr<const kinelab::Points3D>(p))}};
}

TEST(ProgressAndStop, ButterworthReportsEveryLandmark) {
  const auto plugin = kinelab::test::stock_plugin("filter_butterworth");
  TestContext ctx({}, 1);
  plugin.run({{"cutoff_hz", kinelab::Value(6.0)}}, trajectories(), ctx);
  EXPECT_EQ(fractions(ctx), (std::vector<double>{1.0 / 3.0, 2.0 / 3.0, 1.0}));
  EXPECT_EQ(texts(ctx), (std::vector<std::string>{"filtered hip", "filtered knee", "filtered ankle"}));
}

TEST(ProgressAndStop, ButterworthStopsWhenAsked) {
  const auto plugin = kinelab::test::stock_plugin("filter_butterworth");
  TestContext ctx({}, 1);
  ctx.request_stop();
  EXPECT_THROW(plugin.run({{"cutoff_hz", kinelab::Value(6.0)}}, trajectories(), ctx), kinelab::Error);
  EXPECT_EQ(fractions(ctx).size(), 1u);
}

}  // namespace
