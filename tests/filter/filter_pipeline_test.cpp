// filter.butterworth, events.detect and events.manual through the CLI (kinelab run).
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "filter_test_data.hpp"
#include "support/test_support.hpp"

namespace {

using kinelab::test::run_kinelab;
using kinelab::test::TempDir;
using namespace kinelab_filter_test;

const char* const kWinterLandmarks[] = {"rib", "hip", "knee", "fibula", "ankle", "heel", "mt5", "toe"};

std::string config(const std::string& name) { return (kinelab::test::source_dir() / "tests/filter/configs" / name).string(); }

// A CSV table: header names and rows of optional numbers (empty cell = missing).
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::optional<double>>> rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    throw std::runtime_error("no column " + name);
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

// A numeric cell, or nothing for an empty (missing) or text cell.
std::optional<double> number_cell(const std::string& cell) {
  if (cell.empty()) return std::nullopt;
  std::size_t used = 0;
  try {
    const double v = std::stod(cell, &used);
    if (used == cell.size()) return v;
  } catch (const std::invalid_argument&) {
  }
  return std::nullopt;
}

Csv read_csv(const std::filesystem::path& file) {
  std::istringstream in(kinelab::test::read_file(file));
  Csv csv;
  std::string line;
  std::getline(in, line);
  csv.header = split(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::optional<double>> row;
    for (const std::string& c : split(line)) row.push_back(number_cell(c));
    row.resize(csv.header.size());
    csv.rows.push_back(row);
  }
  return csv;
}

// Winter's markers as Points3D CSV in metres (Z = 0); `missing` blanks frames of a landmark.
void write_winter_points(const WinterTable& t, const std::filesystem::path& file,
                         const std::map<std::string, std::vector<int>>& missing = {}) {
  std::ostringstream os;
  os.precision(17);
  os << "frame,time_s";
  for (const char* lm : kWinterLandmarks) os << ',' << lm << "_X," << lm << "_Y," << lm << "_Z";
  os << '\n';
  for (Eigen::Index r = 0; r < t.xy_cm.rows(); ++r) {
    os << r << ',' << static_cast<double>(r) / t.fs_hz;
    for (int k = 0; k < 8; ++k) {
      const auto it = missing.find(kWinterLandmarks[k]);
      const bool gap = it != missing.end() && std::find(it->second.begin(), it->second.end(), r) != it->second.end();
      if (gap)
        os << ",,,";
      else
        os << ',' << t.xy_cm(r, 2 * k) / 100.0 << ',' << t.xy_cm(r, 2 * k + 1) / 100.0 << ",0";
    }
    os << '\n';
  }
  kinelab::test::write_file(file, os.str());
}

TEST(FilterPipeline, FixedCutoffOnWinterDataMatchesScipyFiltfilt) {
  KINELAB_REQUIRE_SHARED_DATA(file, "kinematics/WinterTableA1.txt");
  const WinterTable t = read_winter_table(file);
  TempDir tmp;
  // The toe has a 5-frame gap: its runs are filtered separately and the gap stays missing.
  const std::vector<int> gap{40, 41, 42, 43, 44};
  write_winter_points(t, tmp / "winter.csv", {{"toe", gap}});
  const auto r = run_kinelab({"run", config("winter_fixed.yaml"), "--out", (tmp / "out").string(), "--set",
                              "in.file=" + (tmp / "winter.csv").string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const Csv out = read_csv(tmp / "out/points3d.csv");
  ASSERT_EQ(out.rows.size(), 106u);

  const auto ref = run_scipy_reference({"winter", "4", "6"});  // whole columns, cm
  double max_diff_m = 0.0;
  for (int k = 0; k < 7; ++k)  // every landmark but the toe
    for (int axis = 0; axis < 2; ++axis) {
      const std::size_t col = out.column(std::string(kWinterLandmarks[k]) + (axis ? "_Y" : "_X"));
      for (std::size_t row = 0; row < 106; ++row) {
        const double want_m = numbers_of(ref[row + 1]).at(static_cast<std::size_t>(2 * k + axis)) / 100.0;
        ASSERT_TRUE(out.rows[row][col]);
        max_diff_m = std::max(max_diff_m, std::abs(*out.rows[row][col] - want_m));
      }
    }
  // 1e-9 cm as in the SDK test, i.e. 1e-11 m; the CSV round-trips doubles exactly.
  EXPECT_LT(max_diff_m, 1e-11);
  // The toe: missing in the gap, and each run equal to scipy on that run alone.
  const std::size_t toe_y = out.column("toe_Y");
  for (int f : gap) EXPECT_FALSE(out.rows[static_cast<std::size_t>(f)][toe_y]) << f;
  struct Run {
    int begin, length;
  };
  for (const Run run : {Run{0, 40}, Run{45, 61}}) {
    write_table(tmp / "run.txt", Eigen::MatrixXd(t.xy_cm.col(15).segment(run.begin, run.length) / 100.0));
    const auto lines = run_scipy_reference({"filtfilt", "4", "6", exact(t.fs_hz), (tmp / "run.txt").string()});
    for (int i = 0; i < run.length; ++i) {
      const auto& cell = out.rows[static_cast<std::size_t>(run.begin + i)][toe_y];
      ASSERT_TRUE(cell);
      EXPECT_NEAR(*cell, numbers_of(lines[static_cast<std::size_t>(i)]).at(0), 1e-11);
    }
  }
  EXPECT_NE(kinelab::test::read_file(tmp / "out/run.log").find("cutoff 6 Hz"), std::string::npos);
}

TEST(FilterPipeline, AutoCutoffArtifactMatchesScipyResidualAnalysis) {
  KINELAB_REQUIRE_SHARED_DATA(file, "kinematics/WinterTableA1.txt");
  const WinterTable t = read_winter_table(file);
  TempDir tmp;
  write_winter_points(t, tmp / "winter.csv");
  const auto r = run_kinelab({"run", config("winter_auto.yaml"), "--out", (tmp / "out").string(), "--set",
                              "in.file=" + (tmp / "winter.csv").string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const Csv cutoffs = read_csv(tmp / "out/smooth_cutoffs.csv");
  ASSERT_EQ(cutoffs.header, (std::vector<std::string>{"channel", "cutoff_hz", "noise_rms", "unit", "samples", "method"}));
  ASSERT_EQ(cutoffs.rows.size(), 8u);
  const std::string text = kinelab::test::read_file(tmp / "out/smooth_cutoffs.csv");
  // Each landmark's X, Y, Z (m) through the independent scipy implementation.
  std::vector<std::vector<std::string>> commands;
  for (int k = 0; k < 8; ++k) {
    Eigen::MatrixXd xyz = Eigen::MatrixXd::Zero(106, 3);
    xyz.col(0) = t.xy_cm.col(2 * k) / 100.0;
    xyz.col(1) = t.xy_cm.col(2 * k + 1) / 100.0;
    const std::string name = "xyz" + std::to_string(k) + ".txt";
    write_table(tmp / name, xyz);
    commands.push_back({"residual", "4", "100", "0.3", "0.7", (tmp / name).string(), exact(t.fs_hz)});
  }
  const auto outputs = run_scipy_batch(commands);
  for (int k = 0; k < 8; ++k) {
    SCOPED_TRACE(kWinterLandmarks[k]);
    EXPECT_NE(text.find(std::string("\n") + kWinterLandmarks[k] + ","), std::string::npos);
    const double want_hz = numbers_of(outputs[static_cast<std::size_t>(k)].back(), 1).at(0);
    ASSERT_TRUE(cutoffs.rows[static_cast<std::size_t>(k)][1]);
    // The CSV has 10 significant digits; the implementations agree to ~1e-9 Hz.
    EXPECT_NEAR(*cutoffs.rows[static_cast<std::size_t>(k)][1], want_hz, 1e-6);
    EXPECT_GT(want_hz, 4.0);
    EXPECT_LT(want_hz, 8.0);
  }
  EXPECT_NE(kinelab::test::read_file(tmp / "out/run.log").find("residual analysis: 'toe' cutoff"), std::string::npos);
}

TEST(FilterPipeline, AllMissingLandmarkStaysMissingWithAWarning) {
  KINELAB_REQUIRE_SHARED_DATA(file, "kinematics/WinterTableA1.txt");
  const WinterTable t = read_winter_table(file);
  TempDir tmp;
  std::vector<int> all(106);
  for (int i = 0; i < 106; ++i) all[static_cast<std::size_t>(i)] = i;
  write_winter_points(t, tmp / "winter.csv", {{"heel", all}});
  const auto r = run_kinelab({"run", config("winter_auto.yaml"), "--out", (tmp / "out").string(), "--set",
                              "in.file=" + (tmp / "winter.csv").string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const Csv out = read_csv(tmp / "out/points3d.csv");
  const std::size_t heel_x = out.column("heel_X");
  for (const auto& row : out.rows) EXPECT_FALSE(row[heel_x]);
  EXPECT_NE(kinelab::test::read_file(tmp / "out/run.log").find("all samples missing, left missing: heel"), std::string::npos);
  EXPECT_NE(kinelab::test::read_file(tmp / "out/smooth_cutoffs.csv").find("heel,,0,m,0,all missing"), std::string::npos);
}

TEST(FilterPipeline, CutoffAtOrAboveNyquistFailsTheStage) {
  KINELAB_REQUIRE_SHARED_DATA(file, "kinematics/WinterTableA1.txt");
  const WinterTable t = read_winter_table(file);
  TempDir tmp;
  write_winter_points(t, tmp / "winter.csv");
  const auto r = run_kinelab({"run", config("winter_fixed.yaml"), "--out", (tmp / "out").string(), "--set",
                              "in.file=" + (tmp / "winter.csv").string(), "--set", "smooth.cutoff_hz=40"});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("stage 'smooth' (filter.butterworth) failed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Nyquist"), std::string::npos) << r.err;
}

TEST(FilterPipeline, OddOrderAndZeroCutoffAreConfigErrors) {
  for (const std::string& set : {std::string("smooth.order=5"), std::string("smooth.cutoff_hz=0")}) {
    const auto r = run_kinelab({"validate", config("winter_fixed.yaml"), "--set", set});
    EXPECT_EQ(r.exit_code, 2) << set << r.out << r.err;
    const std::string param = set.substr(7, set.find('=') - 7);
    EXPECT_NE((r.out + r.err).find(param), std::string::npos) << r.out << r.err;
  }
}

// A right toe at rest at 0.02 m, then a ballistic flight from takeoff_s at v0; 100 Hz.
void write_toe(const std::filesystem::path& file, double takeoff_s, double v0_mps, double fps, int frames) {
  std::ostringstream os;
  os.precision(17);
  os << "frame,time_s,right_toe_X,right_toe_Y,right_toe_Z\n";
  const double flight_s = 2.0 * v0_mps / 9.81;
  for (int f = 0; f < frames; ++f) {
    const double ts = f / fps, u = ts - takeoff_s;
    const double y = (u > 0.0 && u < flight_s) ? 0.02 + v0_mps * u - 0.5 * 9.81 * u * u : 0.02;
    os << f << ',' << ts << ',' << 3.0 * ts << ',' << y << ",0.1\n";
  }
  kinelab::test::write_file(file, os.str());
}

// "<name> at <t> s" lines of a run log.
std::vector<std::pair<std::string, double>> logged_events(const std::string& log) {
  std::vector<std::pair<std::string, double>> events;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    // "[time] [info] [stage] <name> at <t> s (<detail>)"
    const std::size_t at = line.find(" at ");
    if (at == std::string::npos || line.find(" s (", at) == std::string::npos) continue;
    const std::size_t tag_end = line.rfind("] ", at);
    if (tag_end == std::string::npos) continue;
    const std::size_t name_begin = tag_end + 2;
    events.emplace_back(line.substr(name_begin, at - name_begin), std::stod(line.substr(at + 4)));
  }
  return events;
}

TEST(EventsPipeline, DetectFindsTheSyntheticTakeoffAndTouchdown) {
  TempDir tmp;
  const double takeoff_s = 0.3013, v0 = 2.5, fps = 100.0;
  write_toe(tmp / "toe.csv", takeoff_s, v0, fps, 120);
  const auto r = run_kinelab({"run", config("events_detect.yaml"), "--out", (tmp / "out").string(), "--set",
                              "in.file=" + (tmp / "toe.csv").string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto events = logged_events(kinelab::test::read_file(tmp / "out/run.log"));
  ASSERT_EQ(events.size(), 2u) << kinelab::test::read_file(tmp / "out/run.log");
  EXPECT_EQ(events[0].first, "takeoff");
  EXPECT_EQ(events[1].first, "touchdown");
  // No noise, 20 Hz filter: one frame plus the filter's blur (~5 ms, see
  // contact_events_test), 15 ms.
  EXPECT_NEAR(events[0].second, takeoff_s, 0.015);
  EXPECT_NEAR(events[1].second, takeoff_s + 2.0 * v0 / 9.81, 0.015);
}

TEST(EventsPipeline, DetectRejectsALandmarkTheModelLacks) {
  const auto r = run_kinelab({"validate", config("events_detect.yaml"), "--set", "contacts.landmark=nose"});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE((r.out + r.err).find("not in body model 'hurdler'"), std::string::npos) << r.out << r.err;
}

TEST(EventsPipeline, ManualEventsFromTimesAndFrames) {
  TempDir tmp;
  write_toe(tmp / "toe.csv", 0.3, 2.0, 100.0, 60);
  const auto r = run_kinelab({"run", config("events_manual.yaml"), "--out", (tmp / "out").string(), "--set",
                              "in.file=" + (tmp / "toe.csv").string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto events = logged_events(kinelab::test::read_file(tmp / "out/run.log"));
  ASSERT_EQ(events.size(), 3u);
  // In time order: takeoff (frame 12 = 0.12 s), touchdown (frame 30 = 0.3 s), then 0.5 s.
  EXPECT_EQ(events[0].first, "takeoff");
  EXPECT_NEAR(events[0].second, 0.12, 1e-9);
  EXPECT_EQ(events[1].first, "touchdown");
  EXPECT_NEAR(events[1].second, 0.30, 1e-9);
  EXPECT_EQ(events[2].first, "hurdle_clearance");
  EXPECT_NEAR(events[2].second, 0.5, 1e-9);

  const auto alone = run_kinelab({"run", config("events_manual_no_input.yaml"), "--out", (tmp / "out2").string()});
  ASSERT_EQ(alone.exit_code, 0) << alone.out << alone.err;
  const auto e2 = logged_events(kinelab::test::read_file(tmp / "out2/run.log"));
  ASSERT_EQ(e2.size(), 1u);
  EXPECT_NEAR(e2[0].second, 0.25, 1e-9);  // frame 50 at 200 fps
}

TEST(EventsPipeline, ManualRejectsBadEventLists) {
  const auto twice = run_kinelab({"validate", config("events_manual.yaml"), "--set", "marks.events={touchdown: 0.3}"});
  EXPECT_EQ(twice.exit_code, 2) << twice.out << twice.err;
  EXPECT_NE((twice.out + twice.err).find("both as a time and as a frame"), std::string::npos) << twice.out << twice.err;
  const auto fraction = run_kinelab({"validate", config("events_manual.yaml"), "--set", "marks.frames={touchdown: 30.5}"});
  EXPECT_EQ(fraction.exit_code, 2) << fraction.out << fraction.err;
  EXPECT_NE((fraction.out + fraction.err).find("whole number"), std::string::npos) << fraction.out << fraction.err;
}

}  // namespace
