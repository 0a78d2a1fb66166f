// Data flowing through a pipeline of every plugin kind: outputs reach the input port of
// their kind, `many` ports take values in `inputs:` order, and a pass-through stage hands
// on the very object it received (the host copies nothing).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "host_test_helpers.hpp"

namespace {

namespace fs = std::filesystem;
namespace th = kinelab::test::host;
using kinelab::test::read_file;
using kinelab::test::TempDir;
using kinelab::test::write_file;

/// Rows of a CSV file as numbers (header skipped; cells that are not numbers are NaN).
std::vector<std::vector<std::string>> csv_cells(const fs::path& file) {
  std::vector<std::vector<std::string>> rows;
  const auto lines = th::lines_of(read_file(file));
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<std::string> cells;
    std::istringstream in(lines[i]);
    for (std::string c; std::getline(in, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

TEST(HostDataflow, PipelineOfEveryKind) {
  TempDir dir;
  write_file(dir / "p.yaml",
             "kinelab: 1\nname: every-kind\nstages:\n"
             "  - {id: left, use: fixture.points2d, with: {camera: left}}\n"
             "  - {id: right, use: fixture.points2d, with: {camera: right}}\n"
             "  - {id: calib, use: fixture.calibration, inputs: [left, right]}\n"
             "  - {id: sync, use: fixture.sync, inputs: [left, right], with: {offset_s: {left: -0.5}}}\n"
             "  - {id: recon, use: fixture.reconstruct, inputs: [sync, calib]}\n"
             "  - {id: smooth, use: fixture.passthrough, inputs: [recon]}\n"
             "  - {id: kneex, use: fixture.metric, inputs: [smooth], with: {landmark: knee}}\n"
             "  - {id: rise, use: fixture.events, inputs: [kneex], with: {threshold: 0.0125}}\n"
             "  - {id: stick, use: fixture.renderer, inputs: [smooth], with: {width_px: 100}}\n"
             "  - {id: series, use: fixture.exporter, inputs: [kneex], with: {file: tables/series.csv}}\n"
             "  - {id: events, use: fixture.exporter, inputs: [rise], with: {what: events, file: tables/events.csv}}\n");
  const auto r = th::cli({"run", (dir / "p.yaml").string(), "--out", (dir / "out").string()},
                             th::plugin_env({th::fixture_dir("good")}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rec = th::flatten_json_file(dir / "out/run.json");
  EXPECT_EQ(rec.at("stages.#"), "11");
  EXPECT_EQ(rec.at("stages.2.outputs.0"), "cameras: CameraSet: 2 cameras");
  EXPECT_EQ(rec.at("stages.3.outputs.#"), "2");  // a `many` output: one Points2D per camera
  EXPECT_EQ(rec.at("stages.3.outputs.0"), "points: Points2D 'left': 5 frames x 3 landmarks at 100 Hz");
  EXPECT_EQ(rec.at("stages.3.outputs.1"), "points: Points2D 'right': 5 frames x 3 landmarks at 100 Hz");

  // fixture.points2d: u = 100 + 10 l + f, v = 200 + 5 l + 0.5 f; fixture.calibration's DLT
  // u = 1000 X + 100, inverted by fixture.reconstruct: X = (10 l + f) / 1000. For the knee
  // (l = 1): X = (10 + f) / 1000 m. Time: sync moved 'left' (the first view) by +0.5 s.
  // The same doubles are computed here as in the plugins, written with 17 digits: exact
  // equality up to one rounding of the mean over two cameras (tolerance 1e-15 m).
  const auto rows = csv_cells(dir / "out/tables/series.csv");
  ASSERT_EQ(rows.size(), 5u);
  for (int f = 0; f < 5; ++f) {
    EXPECT_NEAR(std::stod(rows[f][0]), 0.5 + f / 100.0, 1e-15) << f;
    EXPECT_NEAR(std::stod(rows[f][1]), (10.0 + f) / 1000.0, 1e-15) << f;
  }
  EXPECT_EQ(th::lines_of(read_file(dir / "out/tables/series.csv"))[0], "time_s,knee_x");
  // knee X passes 0.0125 m between f = 2 (0.012) and f = 3 (0.013): one event at t = 0.53 s.
  const auto events = csv_cells(dir / "out/tables/events.csv");
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0][0], "rise");
  EXPECT_NEAR(std::stod(events[0][1]), 0.53, 1e-15);
  EXPECT_EQ(events[0][2], "knee_x reached the threshold");
  EXPECT_NE(read_file(dir / "out/stick.svg").find("width=\"100\""), std::string::npos);
}

TEST(HostDataflow, PassThroughHandsOnTheSameObject) {
  TempDir dir;
  // src -> a -> b -> c -> metric: every stage records the address of the Points3D it saw.
  write_file(dir / "p.yaml",
             "kinelab: 1\nname: same\nstages:\n"
             "  - {id: src, use: fixture.points3d, with: {frames: 1000, address_artifact: true}}\n"
             "  - {id: a, use: fixture.passthrough, inputs: [src], with: {address_artifact: true}}\n"
             "  - {id: b, use: fixture.passthrough, inputs: [a], with: {address_artifact: true}}\n"
             "  - {id: c, use: fixture.passthrough, inputs: [b], with: {address_artifact: true}}\n"
             "  - {id: m, use: fixture.metric, inputs: [c], with: {landmark: hip, address_artifact: true}}\n"
             "  - {id: side, use: fixture.metric, inputs: [src], with: {landmark: knee, address_artifact: true}}\n");
  const auto r = th::cli({"run", (dir / "p.yaml").string(), "--out", (dir / "out").string()},
                             th::plugin_env({th::fixture_dir("good")}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string origin = read_file(dir / "out/src.address.txt");
  ASSERT_EQ(origin.rfind("points3d=0x", 0), 0u) << origin;
  for (const char* stage : {"a", "b", "c", "m", "side"})
    EXPECT_EQ(read_file(dir / "out" / (std::string(stage) + ".address.txt")), origin) << stage;
}

TEST(HostDataflow, SetOverridesAParameter) {
  TempDir dir;
  write_file(dir / "p.yaml",
             "kinelab: 1\nname: set\nstages:\n"
             "  - {id: src, use: fixture.points3d, with: {frames: 3}}\n"
             "  - {id: m, use: fixture.metric, inputs: [src], with: {landmark: hip}}\n"
             "  - {id: out, use: fixture.exporter, inputs: [m]}\n");
  const auto r = th::cli({"run", (dir / "p.yaml").string(), "--out", (dir / "out").string(), "--set", "src.frames=7",
                              "--set", "m.axis=z", "--set", "m.landmark=ankle", "--set", "src.fps=50"},
                             th::plugin_env({th::fixture_dir("good")}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rec = th::flatten_json_file(dir / "out/run.json");
  EXPECT_EQ(rec.at("stages.0.params.frames"), "7");
  EXPECT_EQ(rec.at("stages.0.params.fps"), "50");
  EXPECT_EQ(rec.at("stages.1.params.axis"), "z");
  EXPECT_EQ(rec.at("stages.1.params.landmark"), "ankle");
  // fixture.points3d: Z of landmark 2 (ankle) = 0.05 * 2 * (1 + 0.1 f) m, t = f / 50 s.
  const auto rows = csv_cells(dir / "out/export.csv");
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_EQ(th::lines_of(read_file(dir / "out/export.csv"))[0], "time_s,ankle_z");
  for (int f = 0; f < 7; ++f) {
    EXPECT_NEAR(std::stod(rows[f][0]), f / 50.0, 1e-15);
    EXPECT_NEAR(std::stod(rows[f][1]), 0.1 * (1.0 + 0.1 * f), 1e-15);
  }
  // The config file itself is unchanged by --set.
  EXPECT_NE(read_file(dir / "p.yaml").find("frames: 3"), std::string::npos);
}

// Named input ports: fixture.two_trials takes Points3D on `points` and on `reference`; each
// stage writes which trial (frames, landmarks) arrived on which port.
TEST(HostDataflow, MapFormRoutesEachValueToItsNamedPort) {
  TempDir dir;
  write_file(dir / "p.yaml",
             "kinelab: 1\nname: ports\nstages:\n"
             "  - {id: still, use: fixture.points3d, with: {frames: 2, landmarks: [head]}}\n"
             "  - {id: dyn, use: fixture.points3d, with: {frames: 7, landmarks: [hip, knee]}}\n"
             "  - {id: flow, use: fixture.two_trials, inputs: {points: dyn, reference: still}}\n"
             "  - id: swapped\n"
             "    use: fixture.two_trials\n"
             "    inputs:\n"
             "      points: still\n"
             "      reference: dyn\n");
  const auto r = th::cli({"run", (dir / "p.yaml").string(), "--out", (dir / "out").string()},
                         th::plugin_env({th::fixture_dir("good")}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(dir / "out/flow.ports.txt"), "points: 7 frames, hip knee\nreference: 2 frames, head\n");
  EXPECT_EQ(read_file(dir / "out/swapped.ports.txt"), "points: 2 frames, head\nreference: 7 frames, hip knee\n");
}

TEST(HostDataflow, StageDotPortPicksOneOutput) {
  // fixture.pair gives `first` (3 frames, landmark a) and `second` (4 frames, b c).
  TempDir dir;
  write_file(dir / "p.yaml",
             "kinelab: 1\nname: ports\nstages:\n"
             "  - {id: pair, use: fixture.pair}\n"
             "  - {id: pass, use: fixture.passthrough, inputs: [pair.second]}\n"
             "  - {id: named, use: fixture.two_trials, inputs: {points: pair.second, reference: pair.first}}\n"
             "  - {id: mixed, use: fixture.two_trials, inputs: {points: pair.first, reference: pass}}\n");
  const auto r = th::cli({"run", (dir / "p.yaml").string(), "--out", (dir / "out").string()},
                         th::plugin_env({th::fixture_dir("good")}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(dir / "out/named.ports.txt"), "points: 4 frames, b c\nreference: 3 frames, a\n");
  EXPECT_EQ(read_file(dir / "out/mixed.ports.txt"), "points: 3 frames, a\nreference: 4 frames, b c\n");
}

TEST(HostDataflow, MapFormFeedsAManyPortInListOrder) {
  // fixture.sync gives one Points2D per camera on a `many` port, in the order it received them.
  TempDir dir;
  write_file(dir / "p.yaml",
             "kinelab: 1\nname: ports\nstages:\n"
             "  - {id: left, use: fixture.points2d, with: {camera: left}}\n"
             "  - {id: right, use: fixture.points2d, with: {camera: right}}\n"
             "  - {id: sync, use: fixture.sync, inputs: {points: [right, left]}}\n");
  const auto r = th::cli({"run", (dir / "p.yaml").string(), "--out", (dir / "out").string()},
                         th::plugin_env({th::fixture_dir("good")}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rec = th::flatten_json_file(dir / "out/run.json");
  EXPECT_EQ(rec.at("stages.2.outputs.#"), "2");
  EXPECT_EQ(rec.at("stages.2.outputs.0"), "points: Points2D 'right': 5 frames x 3 landmarks at 100 Hz");
  EXPECT_EQ(rec.at("stages.2.outputs.1"), "points: Points2D 'left': 5 frames x 3 landmarks at 100 Hz");
}

}  // namespace
