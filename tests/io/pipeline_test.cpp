// The io plugins through the CLI: configs in tests/io/configs run, write the documented
// files, and their failures come out with the host's exit codes and messages.
#include <cmath>

#include <gtest/gtest.h>

#include <kinelab/io/csv_table.hpp>

#include "support/test_support.hpp"

namespace {

using kinelab::test::run_kinelab;

std::string config(const std::string& name) { return (kinelab::test::source_dir() / "tests/io/configs" / name).string(); }

TEST(IoPipeline, FillAndExport) {
  kinelab::test::TempDir out;
  const auto r = run_kinelab({"run", config("fill_and_export.yaml"), "--out", out.path().string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  ASSERT_TRUE(std::filesystem::exists(out / "filled_points3d_residuals.csv"));
  const auto t = kinelab::io::read_csv(out / "filled_points3d.csv");
  ASSERT_EQ(t.names(), (std::vector<std::string>{"frame", "time_s", "hip_X", "hip_Y", "hip_Z"}));
  ASSERT_EQ(t.rows, 12u);
  // Frames 2-3 (a 2-frame gap) are filled on the straight line X = 0.01 f (1e-15 m: rounding);
  // frames 6-9 (4 frames > max_gap 2) stay empty.
  for (std::size_t f : {2u, 3u}) {
    EXPECT_NEAR(t.at(f, 2), 0.01 * static_cast<double>(f), 1e-15) << f;
    EXPECT_NEAR(t.at(f, 3), 1.0, 1e-15);
    EXPECT_NEAR(t.at(f, 4), 0.5, 1e-15);
  }
  for (std::size_t f = 6; f <= 9; ++f) EXPECT_TRUE(std::isnan(t.at(f, 2))) << f;
  EXPECT_EQ(t.at(11, 1), 0.11);  // time_s of frame 11 at the inferred 100 Hz
  const auto residuals = kinelab::io::read_csv(out / "filled_points3d_residuals.csv");
  EXPECT_EQ(residuals.at(2, 3), 0.0);  // filled: 0 cameras
}

TEST(IoPipeline, SyncTwoCamerasRuns) {
  kinelab::test::TempDir out;
  const auto r = run_kinelab({"run", config("sync_two_cameras.yaml"), "--out", out.path().string()});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
}

TEST(IoPipeline, OtherInputsRun) {
  kinelab::test::TempDir out;
  const auto r = run_kinelab({"run", config("other_inputs.yaml"), "--out", out.path().string()});
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
}

TEST(IoPipeline, MissingSyncFrameFailsTheStage) {
  kinelab::test::TempDir out;
  const auto r = run_kinelab({"run", config("sync_two_cameras.yaml"), "--out", out.path().string(), "--set",
                              "sync.sync_frames={left: 4}"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE((r.out + r.err).find("stage 'sync' (sync.spline) failed: kinelab::DataError: camera 'right' has no entry in sync_frames"),
            std::string::npos)
      << r.out << r.err;
}

TEST(IoPipeline, BottomLeftWithoutHeightIsAConfigError) {
  const auto r = run_kinelab({"validate", config("sync_two_cameras.yaml"), "--set", "left.origin=bottom-left"});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE((r.out + r.err).find("origin: bottom-left needs image_height"), std::string::npos) << r.out << r.err;
}

TEST(IoPipeline, MalformedInputNamesFileAndLine) {
  kinelab::test::TempDir dir;
  kinelab::test::write_file(dir / "bad.csv", "frame,knee_x,knee_y\n0,1,2\n1,1,oops\n");
  kinelab::test::TempDir out;
  const auto r = run_kinelab({"run", config("sync_two_cameras.yaml"), "--out", out.path().string(), "--set",
                              "left.file=" + (dir / "bad.csv").string()});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE((r.out + r.err).find("bad.csv:3: column 'knee_y': 'oops' is not a number"), std::string::npos)
      << r.out << r.err;
}

}  // namespace
