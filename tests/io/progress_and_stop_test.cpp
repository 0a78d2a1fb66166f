// The stock stages whose work grows with the capture report progress and honour a stop
// request: sync.spline (per block of landmarks) and filter.butterworth (per landmark).
#include <cmath>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "plugin_harness.hpp"
#include "support/test_support.hpp"

namespace {

using kinelab::test::LoadedPlugin;

/// A StageContext that records progress() and answers stop_requested() as told.
class RecordingContext final : public kinelab::StageContext {
 public:
  explicit RecordingContext(bool stop) : stop_(stop) {}
  const std::string& stage_id() const override { return id_; }
  kinelab::Logger& log() override { return logger_; }
  const kinelab::BodyModel* model() const override { return nullptr; }
  unsigned threads() const override { return 1; }  // one thread: fractions in order
  std::filesystem::path write_artifact(const std::string& name, const std::string&,
                                       const std::function<void(std::ostream&)>& write) override {
    std::ostringstream sink;
    write(sink);
    return name;
  }
  std::filesystem::path write_artifact_file(const std::string& name, const std::string&,
                                            const std::function<void(const std::filesystem::path&)>&) override {
    return name;
  }
  void progress(double fraction, std::string_view text) override {
    fractions.push_back(fraction);
    texts.emplace_back(text);
  }
  bool stop_requested() const override { return stop_; }

  std::vector<double> fractions;
  std::vector<std::string> texts;

 private:
  class QuietLogger final : public kinelab::Logger {
   public:
    void log(kinelab::LogLevel, std::string_view) override {}
  };
  std::string id_ = "test";
  QuietLogger logger_;
  bool stop_;
};

// 2 cameras x 10 landmarks: 3 blocks of at most 4 landmarks each per camera.
std::vector<std::pair<std::string, kinelab::Data>> two_cameras() {
  std::vector<std::pair<std::string, kinelab::Data>> inputs;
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

kinelab::Inputs inputs_of(const std::vector<std::pair<std::string, kinelab::Data>>& items) {
  kinelab::Inputs in;
  for (const auto& [port, data] : items) in.add(port, data);
  return in;
}

std::map<std::string, kinelab::Value> sync_params() {
  return {{"sync_frames", kinelab::Value(kinelab::Value::Map{{"left", kinelab::Value(10)}, {"right", kinelab::Value(12)}})}};
}

TEST(ProgressAndStop, SyncSplineReportsEveryBlockUpToOne) {
  LoadedPlugin plugin("sync_spline");
  RecordingContext ctx(false);
  plugin.create(sync_params())->run(inputs_of(two_cameras()), ctx);
  ASSERT_EQ(ctx.fractions.size(), 6u);  // 2 cameras x ceil(10 / 4) blocks
  for (std::size_t i = 0; i < ctx.fractions.size(); ++i)
    EXPECT_DOUBLE_EQ(ctx.fractions[i], static_cast<double>(i + 1) / 6.0);
  EXPECT_EQ(ctx.texts.back(), "6 of 6 landmark blocks resampled");
}

TEST(ProgressAndStop, SyncSplineStopsWhenAsked) {
  LoadedPlugin plugin("sync_spline");
  RecordingContext ctx(true);
  const auto stage = plugin.create(sync_params());
  try {
    stage->run(inputs_of(two_cameras()), ctx);
    FAIL() << "sync.spline ran to the end despite the stop request";
  } catch (const kinelab::Error& e) {
    EXPECT_STREQ(e.what(), "sync.spline stopped at the user's request");
  }
  EXPECT_EQ(ctx.fractions.size(), 1u);  // it stopped after the first block
}

std::vector<std::pair<std::string, kinelab::Data>> trajectories() {
  auto p = std::make_shared<kinelab::Points3D>();
  p->landmarks = {"hip", "knee", "ankle"};
  p->fps = 100.0;
  p->resize_missing(300);
  for (Eigen::Index f = 0; f < 300; ++f)
    for (Eigen::Index l = 0; l < 3; ++l) p->at(f, l) = Eigen::Vector3d::Constant(std::sin(0.03 * static_cast<double>(f + l)));
  return {{"points", kinelab::Data(std::shared_ptr<const kinelab::Points3D>(p))}};
}

TEST(ProgressAndStop, ButterworthReportsEveryLandmark) {
  LoadedPlugin plugin("filter_butterworth");
  RecordingContext ctx(false);
  plugin.create({{"cutoff_hz", kinelab::Value(6.0)}})->run(inputs_of(trajectories()), ctx);
  EXPECT_EQ(ctx.fractions, (std::vector<double>{1.0 / 3.0, 2.0 / 3.0, 1.0}));
  EXPECT_EQ(ctx.texts, (std::vector<std::string>{"filtered hip", "filtered knee", "filtered ankle"}));
}

TEST(ProgressAndStop, ButterworthStopsWhenAsked) {
  LoadedPlugin plugin("filter_butterworth");
  RecordingContext ctx(true);
  const auto stage = plugin.create({{"cutoff_hz", kinelab::Value(6.0)}});
  EXPECT_THROW(stage->run(inputs_of(trajectories()), ctx), kinelab::Error);
  EXPECT_EQ(ctx.fractions.size(), 1u);
}

}  // namespace
