// render.animation through the testing kit on a synthetic walker: one PNG per frame in the
// folder (each an artifact, not blank, of the asked size), the time stamp and frame number
// in each frame's description, the figure where the projection puts it in every frame of a
// followed zoom, progress and stop, and the MP4 path: ffmpeg missing (refused at create with
// the install advice), ffmpeg present (ffprobe counts the frames), ffmpeg failing (a clear
// stage error). Needs an X server (xvfb-run) and the Debian package ffmpeg (ffmpeg, ffprobe).
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <sys/stat.h>

#include "../../plugins/render/common/canvas_layout.hpp"
#include "stick_test_support.hpp"
#include "support/stock_plugin.hpp"
#include "support/test_support.hpp"

namespace {

using kinelab::testing::ParamValues;
using kinelab::testing::TestContext;
using kinelab::Value;
namespace st = stick_test;

constexpr const char* blue = "#1f77b4";  // left side
constexpr const char* red = "#d62728";   // right side

Value size(int w, int h) { return Value(Value::List{Value(w), Value(h)}); }

// Sets PATH for the life of the object, then puts the old one back.
class ScopedPath {
 public:
  explicit ScopedPath(const std::string& path) : old_(std::getenv("PATH") ? std::getenv("PATH") : "") {
    ::setenv("PATH", path.c_str(), 1);
  }
  ~ScopedPath() { ::setenv("PATH", old_.c_str(), 1); }

 private:
  std::string old_;
};

class RenderAnimation : public ::testing::Test {
 protected:
  RenderAnimation() : plugin_(kinelab::test::stock_plugin("render_animation")), model_(st::walker_model()) {}

  kinelab::testing::StageResult run(const ParamValues& params, TestContext& ctx) {
    ctx.set_model(&model_);
    kinelab::testing::PortData inputs{{"points", std::make_shared<const kinelab::Points3D>(points_)}};
    return plugin_.run(params, inputs, ctx);
  }
  std::string create_error(const ParamValues& params) {
    try {
      plugin_.create(params, &model_);
    } catch (const kinelab::ParamError& e) {
      return e.param() + ": " + e.what();
    }
    return "(accepted)";
  }

  kinelab::testing::PluginUnderTest plugin_;
  kinelab::BodyModel model_;
  kinelab::Points3D points_ = st::walker_points(200, 100.0);  // 0 .. 1.99 s
  kinelab::test::TempDir dir_;
};

// 0.50 .. 0.69 s at 100 Hz: rows 50..69, 20 frames, frames/frame_00001.png .. frame_00020.png.
TEST_F(RenderAnimation, WritesOnePngPerFrameEachAnArtifactWithItsTimeAndFrame) {
  TestContext ctx(dir_.path());
  const auto r = run({{"from", 0.5}, {"to", 0.69}, {"size", size(800, 450)}}, ctx);
  ASSERT_EQ(r.artifacts.size(), 20u);
  EXPECT_EQ(r.artifacts.front().name, "frames/frame_00001.png");
  EXPECT_EQ(r.artifacts.back().name, "frames/frame_00020.png");
  EXPECT_NE(r.artifacts.front().description.find("frame 1 of 20 (PNG): t = 0.500 s, frame 50"), std::string::npos)
      << r.artifacts.front().description;
  EXPECT_NE(r.artifacts.back().description.find("t = 0.690 s, frame 69"), std::string::npos);
  const auto l = kinelab_draw::canvas_layout(800, 450);
  const int x1 = l.width_px - l.right, y1 = l.height_px - l.bottom;
  for (const int k : {1, 10, 20}) {
    char name[32];
    std::snprintf(name, sizeof name, "frames/frame_%05d.png", k);
    const st::Image image = st::read_png(dir_ / name);
    EXPECT_EQ(image.width, 800);
    EXPECT_EQ(image.height, 450);
    // Not blank: both sides' links in the pane (one frame: two legs ~150 px long, 1.2 px wide
    // at this size). Counted as ink of the side's colour at least half strength: a vertical
    // 1.2 px line between two pixel columns covers each about half, with exact-area
    // antialiasing no pixel of it has the pure colour.
    EXPECT_GT(st::count_ink(image, blue, 0.5, l.left, l.top, x1, y1), 10) << name;
    EXPECT_GT(st::count_ink(image, red, 0.5, l.left, l.top, x1, y1), 10) << name;
    EXPECT_LT(st::count(image, "#ffffff", 0, 0, 800, 450), 800 * 450 * 99 / 100) << name;
  }
  EXPECT_FALSE(std::filesystem::exists(dir_ / "animation.mp4"));
  ASSERT_EQ(r.progress.size(), 20u);
  EXPECT_DOUBLE_EQ(r.progress.back().fraction, 1.0);
  EXPECT_TRUE(r.logged(kinelab::LogLevel::info, "drew 20 frames, "));
}

// Following the left knee frame by frame with 1 m across: in every frame the pane's centre
// pixel is the left side's blue, and the right knee is red at its projected pixel, the knees'
// X difference times px per m right of it (the sagittal view maps X to the right, Y up; both
// knees are at Y = 0.55 m). The walker moves 1 m/s: a fixed zoom would not keep the knee there.
TEST_F(RenderAnimation, TheFollowedLandmarkLandsAtThePaneCentreInEveryFrame) {
  TestContext ctx(dir_.path());
  run({{"plane", "sagittal"}, {"follow", "left_knee"}, {"zoom_width_m", 1.0}, {"from", 0.2}, {"to", 0.3},
       {"size", size(800, 450)}},
      ctx);
  const auto l = kinelab_draw::canvas_layout(800, 450);
  const int cx = l.left + l.pane().width_px / 2, cy = l.top + l.pane().height_px / 2;
  const double px_per_m = l.pane().width_px / 1.0;
  for (int k = 1; k <= 11; ++k) {
    const Eigen::Index f = 19 + k;  // frame_00001 is row 20 (0.2 s)
    const Eigen::Vector3d lk = points_.at(f, *points_.landmark_index("left_knee"));
    const Eigen::Vector3d rk = points_.at(f, *points_.landmark_index("right_knee"));
    char name[32];
    std::snprintf(name, sizeof name, "frames/frame_%05d.png", k);
    const st::Image image = st::read_png(dir_ / name);
    EXPECT_GT(st::count(image, blue, cx - 2, cy - 2, cx + 3, cy + 3), 0) << name << ": no left-side line at the knee";
    EXPECT_EQ(st::count(image, red, cx - 2, cy - 2, cx + 3, cy + 3), 0) << name;
    const int rx = cx + static_cast<int>(std::lround((rk.x() - lk.x()) * px_per_m));
    const int ry = cy - static_cast<int>(std::lround((rk.y() - lk.y()) * px_per_m));
    EXPECT_GT(st::count(image, red, rx - 2, ry - 2, rx + 3, ry + 3), 0) << name << ": no right-side line at the right knee";
  }
}

// multisamples 0: no antialiasing, so every line pixel is exactly its side's colour; with the
// default 4 the lines' edges are blended with the white (fewer exact pixels, more near ones).
TEST_F(RenderAnimation, MultisamplesZeroDrawsUnblendedLines) {
  const auto exact_and_near = [&](int multisamples) {
    TestContext ctx(dir_.path() / std::to_string(multisamples));
    run({{"from", 0.5}, {"to", 0.5}, {"size", size(800, 450)}, {"multisamples", multisamples}}, ctx);
    const st::Image image = st::read_png(dir_ / std::to_string(multisamples) / "frames/frame_00001.png");
    int exact = 0, blended = 0;
    for (const auto& p : image.rgb) {
      exact += st::near(p, blue, 0) ? 1 : 0;
      blended += (!st::near(p, blue, 0) && st::near(p, blue, 60)) ? 1 : 0;
    }
    return std::pair{exact, blended};
  };
  const auto [exact0, blended0] = exact_and_near(0);
  const auto [exact4, blended4] = exact_and_near(4);
  EXPECT_GT(exact0, 100);
  EXPECT_GT(exact0, exact4);
  EXPECT_GT(blended4, blended0);
}

TEST_F(RenderAnimation, StopsBetweenFramesWhenAsked) {
  TestContext ctx(dir_.path());
  ctx.on_progress([&](double, std::string_view) { ctx.request_stop(); });
  try {
    run({{"from", 0.5}, {"to", 0.69}, {"size", size(400, 300)}}, ctx);
    FAIL() << "the stage did not stop";
  } catch (const kinelab::Error& e) {
    EXPECT_NE(std::string(e.what()).find("stopped on request after frame 1 of 20"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ctx.progress_calls().size(), 1u);
  EXPECT_EQ(ctx.artifacts().size(), 1u);  // the first frame, written before the stop was seen
}

// No ffmpeg on PATH: mp4 and both are refused when the stage is made (validate time), with
// what to do; png needs no ffmpeg and runs.
TEST_F(RenderAnimation, WithoutFfmpegMp4IsRefusedWithTheInstallAdvice) {
  const ScopedPath path(dir_.path().string());  // an empty folder: no ffmpeg
  const std::string want = "format: format: mp4 needs ffmpeg, which is not on PATH: install it (Debian: apt-get "
                           "install ffmpeg) or use format: png";
  EXPECT_EQ(create_error({{"format", "mp4"}}), want);
  EXPECT_NE(create_error({{"format", "both"}}).find("needs ffmpeg, which is not on PATH"), std::string::npos);
  EXPECT_EQ(create_error({{"format", "png"}}), "(accepted)");
  TestContext ctx(dir_.path() / "out");
  EXPECT_EQ(run({{"from", 0.5}, {"to", 0.52}, {"size", size(400, 300)}}, ctx).artifacts.size(), 3u);
}

// format both, 30 frames: the folder's 30 PNGs and an MP4 that ffprobe decodes into 30
// frames at the asked 25 frames/s, of the asked (odd, so padded to even) size.
TEST_F(RenderAnimation, Mp4HasEveryFrameAsFfprobeCountsThem) {
  TestContext ctx(dir_.path());
  const auto r = run({{"format", "both"}, {"from", 1.0}, {"to", 1.29}, {"fps", 25.0}, {"size", size(401, 301)},
                      {"file", "walk.mp4"}},
                     ctx);
  ASSERT_EQ(r.artifacts.size(), 31u);
  EXPECT_EQ(r.artifacts.back().name, "walk.mp4");
  EXPECT_NE(r.artifacts.back().description.find("MP4, 25 frames/s"), std::string::npos) << r.artifacts.back().description;
  const auto probe = kinelab::test::run({"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                                         "-show_entries", "stream=nb_read_frames,r_frame_rate,width,height", "-of",
                                         "default=noprint_wrappers=1", (dir_ / "walk.mp4").string()});
  ASSERT_EQ(probe.exit_code, 0) << "ffprobe (Debian package ffmpeg) failed or is missing: " << probe.err;
  EXPECT_NE(probe.out.find("nb_read_frames=30\n"), std::string::npos) << probe.out;
  EXPECT_NE(probe.out.find("r_frame_rate=25/1\n"), std::string::npos) << probe.out;
  EXPECT_NE(probe.out.find("width=402\n"), std::string::npos) << probe.out;
  EXPECT_NE(probe.out.find("height=302\n"), std::string::npos) << probe.out;
  // Default rate: the trial's 100 Hz, real time.
  TestContext ctx2(dir_.path() / "b");
  run({{"format", "mp4"}, {"from", 1.0}, {"to", 1.09}, {"size", size(400, 300)}}, ctx2);
  ASSERT_EQ(ctx2.artifacts().size(), 1u);
  const auto probe2 = kinelab::test::run({"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                                          "-show_entries", "stream=nb_read_frames,r_frame_rate", "-of",
                                          "default=noprint_wrappers=1", (dir_ / "b" / "animation.mp4").string()});
  EXPECT_NE(probe2.out.find("nb_read_frames=10\n"), std::string::npos) << probe2.out;
  EXPECT_NE(probe2.out.find("r_frame_rate=100/1\n"), std::string::npos) << probe2.out;
}

// An ffmpeg that fails: the stage fails with its exit status and last message, and leaves no
// MP4 (the temporary file is removed).
TEST_F(RenderAnimation, AFailingFfmpegIsAClearStageError) {
  const auto fake = dir_ / "bin" / "ffmpeg";
  kinelab::test::write_file(fake, "#!/bin/sh\necho 'fake ffmpeg: cannot encode' >&2\nexit 3\n");
  ::chmod(fake.c_str(), 0755);
  const ScopedPath path((dir_ / "bin").string());
  TestContext ctx(dir_.path() / "out");
  try {
    run({{"format", "mp4"}, {"from", 1.0}, {"to", 1.5}, {"size", size(400, 300)}}, ctx);
    FAIL() << "the stage did not fail";
  } catch (const kinelab::DataError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("exited with status 3"), std::string::npos) << m;
    EXPECT_NE(m.find("fake ffmpeg: cannot encode"), std::string::npos) << m;
  }
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out" / "animation.mp4"));
  for (const auto& e : std::filesystem::directory_iterator(dir_ / "out")) ADD_FAILURE() << "left behind: " << e.path();
}

TEST_F(RenderAnimation, RefusesBadParamsWithClearMessages) {
  EXPECT_EQ(create_error({{"file", "walk.avi"}}), "file: the video is an MP4: the name must end in .mp4, got 'walk.avi'");
  EXPECT_EQ(create_error({{"follow", "left_kne"}, {"zoom_width_m", 1.0}}),
            "follow: landmark 'left_kne' is not in body model 'walker' (did you mean 'left_knee'?)");
  EXPECT_EQ(create_error({{"follow", "left_knee"}}), "follow: a zoom needs zoom_width_m (the visible width in m)");
  EXPECT_EQ(create_error({{"from", 1.0}, {"to", 0.5}}), "from: from (1 s) is after to (0.5 s)");
  EXPECT_NE(create_error({{"format", "gif"}}).find("format"), std::string::npos);
}

}  // namespace
