// sdk/examples/segment_length tested as a lab tests its own plugin: the library built from
// the example's source, loaded and run by path through the testing kit (kinelab/testing.hpp).
// docs/writing-a-plugin.md ("Testing your plugin") shows this test.
#include <cmath>

#include <gtest/gtest.h>

#include <kinelab/testing.hpp>

namespace {

namespace kt = kinelab::testing;

// hip at the origin and knee 0.4 m below it, moving along X; frame 2 without the knee.
std::shared_ptr<kinelab::Points3D> leg() {
  auto p = std::make_shared<kinelab::Points3D>();
  p->landmarks = {"hip", "knee"};
  p->fps = 100.0;
  p->first_frame = 10;
  p->resize_missing(4);
  for (Eigen::Index f = 0; f < 4; ++f) {
    p->at(f, 0) = Eigen::Vector3d(0.1 * static_cast<double>(f), 1.0, 0.0);
    p->at(f, 1) = Eigen::Vector3d(0.1 * static_cast<double>(f) + 0.3, 0.6, 0.0);  // 0.3 forward, 0.4 down: 0.5 m
  }
  p->at(2, 1) = Eigen::Vector3d::Constant(std::nan(""));
  return p;
}

TEST(SegmentLengthExample, LengthInEveryFrameOnThePointsTimeBase) {
  const auto plugin = kt::PluginUnderTest::load(KIT_SEGMENT_LENGTH_LIBRARY);
  const auto result = plugin.run({{"from", "hip"}, {"to", "knee"}, {"name", "thigh_m"}}, {{"points", leg()}});
  const Eigen::VectorXd length = result.column("thigh_m");
  ASSERT_EQ(length.size(), 4);
  // A 3-4-5 triangle: 0.5 m; the sum of squares of doubles near 0.1 is exact to ~1 ulp.
  for (Eigen::Index f : {0, 1, 3}) EXPECT_NEAR(length[f], 0.5, 1e-15) << f;
  EXPECT_TRUE(std::isnan(length[2]));
  const kinelab::SeriesSet& series = result.series();
  EXPECT_EQ(series.series[0].unit, "m");
  EXPECT_EQ(series.first_frame, 10);
  EXPECT_DOUBLE_EQ(series.fps, 100.0);
  EXPECT_TRUE(result.logged(kinelab::LogLevel::info, "segment length 'thigh_m' over 4 frames"));
}

TEST(SegmentLengthExample, DefaultsAndRefusals) {
  const auto plugin = kt::PluginUnderTest::load(KIT_SEGMENT_LENGTH_LIBRARY);
  EXPECT_EQ(plugin.params({{"from", "hip"}, {"to", "knee"}}).string("name"), "segment_length");
  // The host's own message for a missing required parameter.
  try {
    plugin.params({{"from", "hip"}});
    ADD_FAILURE();
  } catch (const kinelab::ParamError& e) {
    EXPECT_EQ(std::string(e.what()),
              "stage 'test' (metric.segment_length) is missing required parameter 'to' (string, required): "
              "Landmark at the end of the segment");
  }
  try {
    plugin.create({{"from", "hip"}, {"to", "hip"}});
    ADD_FAILURE();
  } catch (const kinelab::ParamError& e) {
    EXPECT_EQ(e.param(), "to");
  }
  kinelab::BodyModel model;
  model.name = "leg";
  model.landmarks = {"hip", "knee"};
  EXPECT_NO_THROW(plugin.create({{"from", "hip"}, {"to", "knee"}}, &model));
  EXPECT_THROW(plugin.create({{"from", "hip"}, {"to", "ankle"}}, &model), kinelab::ParamError);
  try {
    plugin.run({{"from", "hip"}, {"to", "ankle"}}, {{"points", leg()}});
    ADD_FAILURE();
  } catch (const kinelab::DataError& e) {
    EXPECT_NE(std::string(e.what()).find("'ankle'"), std::string::npos) << e.what();
  }
}

}  // namespace
