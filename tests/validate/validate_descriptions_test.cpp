// Mistakes that only the inputs reveal fail `kinelab validate` at their line and column with
// a "did you mean": a camera name under sync.spline's sync_frames, calibrate.dlt's
// image_points and reconstruct.dlt's weights, a camera missing from sync_frames, and a
// landmark typo in metric and event params, with a body model (model:) and without one
// (landmark names from the input file's header), and a renderer's `highlight` naming an
// unknown landmark or link.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "support/test_support.hpp"

namespace {

using kinelab::test::read_file;
using kinelab::test::run_kinelab;
using kinelab::test::TempDir;
using kinelab::test::write_file;

const std::string kData = std::string(KINELAB_SOURCE_DIR) + "/data/hurdling/";

/// The two-camera chain of configs/hurdling.yaml up to the filter (lines 1..19 below), with
/// `sync`, `calib` and `recon` parameters to fill in, and `model:` when `with_model`.
std::string hurdling_head(bool with_model, const std::string& image_points, const std::string& sync_with,
                          const std::string& recon_with) {
  return std::string("kinelab: 1\n") +                                                               // 1
         "name: typo\n" +                                                                            // 2
         (with_model ? "model: " + std::string(KINELAB_SOURCE_DIR) + "/configs/models/hurdler.yaml\n"
                     : std::string("description: no body model\n")) +                               // 3
         "stages:\n" +                                                                               // 4
         "  - {id: left, use: input.points2d, with: {file: " + kData + "left.csv, camera: left, fps: 100}}\n" +  // 5
         "  - {id: right, use: input.points2d, with: {file: " + kData + "right.csv, camera: right, fps: 60}}\n" +  // 6
         "  - id: calib\n" +                                                                         // 7
         "    use: calibrate.dlt\n" +                                                                // 8
         "    with:\n" +                                                                             // 9
         "      control_points: " + kData + "control_points.csv\n" +                                 // 10
         "      image_points: " + image_points + "\n" +                                              // 11
         "  - id: sync\n" +                                                                          // 12
         "    use: sync.spline\n" +                                                                  // 13
         "    inputs: [left, right]\n" +                                                             // 14
         "    with: " + sync_with + "\n" +                                                           // 15
         "  - id: recon\n" +                                                                         // 16
         "    use: reconstruct.dlt\n" +                                                              // 17
         "    inputs: [sync, calib]\n" +                                                             // 18
         "    with: " + recon_with + "\n" +                                                          // 19
         "  - {id: filter, use: filter.butterworth, inputs: [recon], with: {cutoff_hz: 10}}\n";     // 20
}

const std::string kImagePoints = "{left: " + kData + "left_control.csv, right: " + kData + "right_control.csv}";
const std::string kSync = "{sync_frames: {left: 12, right: 7}, rate: 100}";

/// The hurdling chain with `metric` (stage lines from 21 on) appended.
std::string hurdling(bool with_model, const std::string& metric) {
  return hurdling_head(with_model, kImagePoints, kSync, "{}") + metric;
}

/// "{file}:LINE:COLUMN" of the first `needle` on line `line` (1-based) of `config`.
std::string at(const std::string& config, int line, const std::string& needle) {
  std::size_t begin = 0;
  for (int l = 1; l < line; ++l) begin = config.find('\n', begin) + 1;
  const std::string text = config.substr(begin, config.find('\n', begin) - begin);
  const auto column = text.find(needle);
  EXPECT_NE(column, std::string::npos) << needle << " not on line " << line << ": " << text;
  return "{file}:" + std::to_string(line) + ":" + std::to_string(column + 1);
}

/// Validates `config` (written to p.yaml beside `files`): exit status 2 and `expected`
/// ("{file}" = p.yaml) as one of the error lines.
void expect_validate_error(const std::string& config, const std::string& expected,
                           const std::vector<std::pair<std::string, std::string>>& files = {}) {
  TempDir dir;
  const auto file = dir / "p.yaml";
  write_file(file, config);
  for (const auto& [name, text] : files) write_file(dir / name, text);
  const auto r = run_kinelab({"validate", file.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  std::string want = expected;
  want.replace(want.find("{file}"), 6, file.string());
  EXPECT_NE(r.err.find(want + "\n"), std::string::npos) << "expected the line\n" << want << "\nin\n" << r.err;
}

TEST(ValidateDescriptions, TheChainWithoutMistakesIsValid) {
  TempDir dir;
  write_file(dir / "p.yaml", hurdling(true, "  - {id: knee, use: metric.relative_angle, inputs: [filter], "
                                            "with: {a: [left_knee, left_hip], b: [left_knee, left_ankle]}}\n"));
  const auto r = run_kinelab({"validate", (dir / "p.yaml").string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST(ValidateDescriptions, CameraTypoInSyncFrames) {
  const auto config = hurdling_head(true, kImagePoints, "{sync_frames: {lfet: 12, right: 7}, rate: 100}", "{}");
  expect_validate_error(config, at(config, 15, "lfet") +
                                    ": error: parameter 'sync_frames' of stage 'sync' (sync.spline): unknown camera "
                                    "'lfet' (did you mean 'left'?); the inputs have cameras: left, right");
}

TEST(ValidateDescriptions, CameraMissingFromSyncFrames) {
  const auto config = hurdling_head(true, kImagePoints, "{sync_frames: {left: 12}, rate: 100}", "{}");
  expect_validate_error(config, at(config, 15, "sync_frames") +
                                    ": error: parameter 'sync_frames' of stage 'sync' (sync.spline): no entry for "
                                    "camera 'right' in sync_frames; the inputs have cameras: left, right");
}

TEST(ValidateDescriptions, SubframeEstimateWithoutTheCalibration) {
  // The sync stage's inputs (line 14) name no calibration: the estimate cannot run.
  const auto config =
      hurdling_head(true, kImagePoints, "{sync_frames: {left: 12, right: 7}, rate: 100, subframe: estimate}", "{}");
  expect_validate_error(config, at(config, 15, "subframe") +
                                    ": error: parameter 'subframe' of stage 'sync' (sync.spline): subframe: estimate "
                                    "needs the calibration: add the calibration stage to `inputs:`, e.g. "
                                    "`inputs: [left, right, calib]`");
}

TEST(ValidateDescriptions, CameraTypoInImagePoints) {
  const auto config =
      hurdling_head(true, "{left: " + kData + "left_control.csv, rigth: " + kData + "right_control.csv}", kSync, "{}");
  expect_validate_error(config, at(config, 11, "rigth") +
                                    ": error: parameter 'image_points' of stage 'calib' (calibrate.dlt): camera 'rigth' "
                                    "is not among the cameras of the 2D points (did you mean 'right'?); they are left, "
                                    "right (found by stage 'recon' (reconstruct.dlt))");
}

TEST(ValidateDescriptions, CameraTypoInWeights) {
  const auto config = hurdling_head(true, kImagePoints, kSync, "{weights: {left: 1, rigth: 2}}");
  expect_validate_error(config, at(config, 19, "rigth") +
                                    ": error: parameter 'weights' of stage 'recon' (reconstruct.dlt): unknown camera "
                                    "'rigth' (did you mean 'right'?); the inputs have cameras: left, right");
}

TEST(ValidateDescriptions, LandmarkTypoWithoutAModelFromTheTwoDimensionalHeaders) {
  // No model: the landmarks come from left.csv and right.csv's headers, through sync,
  // reconstruction and the filter.
  const auto config = hurdling(false, "  - {id: knee, use: metric.relative_angle, inputs: [filter], "
                                      "with: {a: [left_knee, left_hpi], b: [left_knee, left_ankle]}}\n");
  expect_validate_error(config, at(config, 21, "a: ") +
                                    ": error: parameter 'a' of stage 'knee' (metric.relative_angle): unknown landmark "
                                    "'left_hpi' (did you mean 'left_hip'?); the inputs have landmarks: head, "
                                    "right_shoulder, left_shoulder, right_elbow, left_elbow, right_wrist, left_wrist, "
                                    "right_hip, left_hip, right_knee, left_knee, right_ankle, left_ankle, right_toe, "
                                    "left_toe");
}

// A 3D trajectory file with the model's left-leg landmarks (only its header matters here).
const std::string kPoints3d =
    "frame,time_s,left_hip_X,left_hip_Y,left_hip_Z,left_knee_X,left_knee_Y,left_knee_Z,"
    "left_ankle_X,left_ankle_Y,left_ankle_Z,left_toe_X,left_toe_Y,left_toe_Z\n"
    "0,0,0,1,0,0,0.5,0,0,0.1,0,0.1,0,0\n";
const std::string kLandmarks = "the inputs have landmarks: left_hip, left_knee, left_ankle, left_toe";

/// A landmark typo in a metric or event stage.
struct LandmarkTypo {
  std::string stage;   ///< the stage line (after "  - ")
  std::string param;   ///< the parameter whose key the error points at
  std::string typo, meant;
};

std::vector<LandmarkTypo> landmark_typos() {
  return {
      {"{id: m, use: metric.relative_angle, inputs: [pts], with: {a: [left_knee, left_hpi], b: [left_knee, left_ankle]}}",
       "a", "left_hpi", "left_hip"},
      {"{id: m, use: metric.euler, inputs: [pts], with: {segment: [left_hip, left_knee], adjacent: [left_knee, left_ankel]}}",
       "adjacent", "left_ankel", "left_ankle"},
      {"{id: m, use: metric.projected_angle, inputs: [pts], with: {a: [left_hip, left_knee], b: [left_knee, "
       "left_ankel], view: Z}}",
       "b", "left_ankel", "left_ankle"},
      {"{id: m, use: metric.plane_angle, inputs: [pts], with: {segment: [left_hip, left_kneee], plane: XY, axis: X}}",
       "segment", "left_kneee", "left_knee"},
      {"{id: m, use: metric.joint_angles, inputs: [pts], with: {joint: knee, side: left, landmarks: {ankle: left_ankel}}}",
       "ankle", "left_ankel", "left_ankle"},
      {"{id: m, use: events.detect, inputs: [pts], with: {landmark: left_teo, height_threshold_m: 0.05}}", "landmark",
       "left_teo", "left_toe"},
  };
}

TEST(ValidateDescriptions, LandmarkTyposInMetricsWithAndWithoutAModel) {
  for (const auto& t : landmark_typos()) {
    SCOPED_TRACE(t.stage);
    const std::string plugin = t.stage.substr(t.stage.find("use: ") + 5, t.stage.find(',', t.stage.find("use: ")) -
                                                                             t.stage.find("use: ") - 5);
    const std::string param = t.param == "ankle" ? "landmarks" : t.param;
    // Without model: the names come from pts.csv's header (input.points3d reads only that).
    const std::string without = "kinelab: 1\nname: typo\nstages:\n  - {id: pts, use: input.points3d, with: {file: "
                                "pts.csv}}\n  - " + t.stage + "\n";
    expect_validate_error(without,
                          at(without, 5, t.param + ": ") + ": error: parameter '" + param + "' of stage 'm' (" + plugin +
                              "): unknown landmark '" + t.typo + "' (did you mean '" + t.meant + "'?); " + kLandmarks,
                          {{"pts.csv", kPoints3d}});
    // With the model: the model's landmarks (checked when the stage is built).
    const std::string with = "kinelab: 1\nname: typo\nmodel: " + std::string(KINELAB_SOURCE_DIR) +
                             "/configs/models/hurdler.yaml\nstages:\n  - {id: pts, use: input.points3d, with: {file: "
                             "pts.csv}}\n  - " + t.stage + "\n";
    expect_validate_error(with,
                          at(with, 6, param + ": ") + ": error: parameter '" + param + "' of stage 'm' (" + plugin +
                              "): landmark '" + t.typo + "' is not in body model 'hurdler' (did you mean '" + t.meant +
                              "'?)",
                          {{"pts.csv", kPoints3d}});
  }
}

TEST(ValidateDescriptions, SeriesNameTypoInAFilterOfAMetricsSeries) {
  // The knee angle's series names (knee, knee_flag) come from relative_angle's describe();
  // filter.butterworth checks its series_names against them.
  const auto config = hurdling(true, "  - {id: knee, use: metric.relative_angle, inputs: [filter], "
                                     "with: {a: [left_knee, left_hip], b: [left_knee, left_ankle], name: knee}}\n"
                                     "  - {id: smooth, use: filter.butterworth, inputs: [knee], "
                                     "with: {cutoff_hz: 6, series_names: [kne]}}\n");
  expect_validate_error(config, at(config, 22, "series_names") +
                                    ": error: parameter 'series_names' of stage 'smooth' (filter.butterworth): unknown "
                                    "series 'kne' (did you mean 'knee'?); the inputs have series: knee, knee_flag");
}

TEST(ValidateDescriptions, CamerasFromADltdvHeaderAndADeepLabCutStage) {
  // input.dltdv without `cameras` names the cameras of its header cam1, cam2 (the file has
  // two); input.deeplabcut's camera is its `camera`.
  const std::string io = std::string(KINELAB_SOURCE_DIR) + "/tests/io/data/";
  const std::string config = "kinelab: 1\nname: typo\nstages:\n"
                             "  - {id: dltdv, use: input.dltdv, with: {file: " + io + "dltdv_xypts.csv, fps: 60}}\n"
                             "  - {id: dlc, use: input.deeplabcut, with: {file: " + io +
                             "deeplabcut_single.csv, camera: front, fps: 120}}\n"
                             "  - {id: sync, use: sync.spline, inputs: [dltdv, dlc], with: {sync_frames: {cam1: 1, cam2: 1, "
                             "frnot: 0}}}\n";
  expect_validate_error(config, at(config, 6, "frnot") +
                                    ": error: parameter 'sync_frames' of stage 'sync' (sync.spline): unknown camera "
                                    "'frnot' (did you mean 'front'?); the inputs have cameras: cam1, cam2, front");
}

TEST(ValidateDescriptions, UnknownLandmarkOrLinkInARenderersHighlight) {
  // render.stick's and render.four_pane's `highlight` name model links by their landmarks: a
  // typo of a landmark, and two landmarks no link joins, fail at the parameter's line.
  const auto stick = hurdling(true, "  - {id: pic, use: render.stick, inputs: [filter], "
                                    "with: {highlight: [[left_hip, left_kene]]}}\n");
  expect_validate_error(stick, at(stick, 21, "highlight") +
                                   ": error: parameter 'highlight' of stage 'pic' (render.stick): landmark 'left_kene' "
                                   "is not in body model 'hurdler' (did you mean 'left_knee'?)");
  const auto four = hurdling(true, "  - {id: four, use: render.four_pane, inputs: [filter], "
                                   "with: {at: 0.5, highlight: [[left_knee, left_ankle], [left_ankle, left_knee], "
                                   "[left_hip, left_ankle]]}}\n");
  expect_validate_error(four, at(four, 21, "highlight") +
                                  ": error: parameter 'highlight' of stage 'four' (render.four_pane): no link "
                                  "left_hip-left_ankle in body model 'hurdler' (did you mean 'left_hip-left_knee'?)");
}

}  // namespace
