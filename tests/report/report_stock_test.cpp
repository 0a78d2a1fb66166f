// The stock run's report (configs/hurdling.yaml, what scripts/demo runs): report.md and a
// self-contained report.html with every figure the run drew embedded and nothing linked,
// the paper's findings beside kinelab's values as the run's CSV files give them, the sync
// offsets of sync.json, the truth error computed here independently; and the page opened in
// headless Chromium: drawn, not blank, the stick view moving when played, no console error.
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <regex>
#include <string>
#include <vector>
#include <sstream>

#include <gtest/gtest.h>

#include <kinelab/io/csv_table.hpp>
#include <kinelab/number_text.hpp>

#include "html_attributes.hpp"
#include "support/test_support.hpp"

namespace {

using kinelab::test::attribute_values;

namespace fs = std::filesystem;
using kinelab::io::read_csv;

class HurdlingReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = new kinelab::test::TempDir();
    const auto start = std::chrono::steady_clock::now();
    const auto r = kinelab::test::run_kinelab(
        {"run", (kinelab::test::source_dir() / "configs/hurdling.yaml").string(), "--out", out_->path().string()});
    // Printed, not asserted (timing is never asserted in tests): docs/hurdling.md quotes it.
    std::cout << "stock run with the report: "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
    exit_code_ = r.exit_code;
    err_ = r.err;
  }
  static void TearDownTestSuite() { delete out_; }
  void SetUp() override { ASSERT_EQ(exit_code_, 0) << err_; }
  static fs::path result(const std::string& f) { return out_->path() / f; }
  static std::string md() { return kinelab::test::read_file(result("report.md")); }
  static std::string html() { return kinelab::test::read_file(result("report.html")); }

  // The time of the k-th (1-based) event `name` of `landmark` in events.csv (time_s,event,detail).
  static double event_time(const std::string& name, const std::string& landmark, int k) {
    std::istringstream in(kinelab::test::read_file(result("events.csv")));
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      const auto c1 = line.find(','), c2 = line.find(',', c1 + 1);
      if (line.substr(c1 + 1, c2 - c1 - 1) == name && line.find(landmark, c2) != std::string::npos && --k == 0)
        return std::stod(line.substr(0, c1));
    }
    ADD_FAILURE() << "no event " << name << " of " << landmark << " in events.csv";
    return std::nan("");
  }

  // Column `name` of series.csv at `t`, linear between the two rows around it.
  static double series_at(const std::string& name, double t) {
    const auto table = read_csv(result("series.csv"));
    const auto tc = table.column("time_s").value(), vc = table.column(name).value();
    for (std::size_t r = 0; r + 1 < table.rows; ++r) {
      const double t0 = table.at(r, tc), t1 = table.at(r + 1, tc);
      if (t >= t0 - 1e-9 && t <= t1 + 1e-9) return table.at(r, vc) + (table.at(r + 1, vc) - table.at(r, vc)) * (t - t0) / (t1 - t0);
    }
    return std::nan("");
  }

  // The Markdown table row that starts with `first_cell`, split into cells.
  static std::vector<std::string> row(const std::string& text, const std::string& first_cell) {
    const auto at = text.find("| " + first_cell + " |");
    if (at == std::string::npos) return {};
    std::vector<std::string> cells;
    std::istringstream line(text.substr(at + 1, text.find('\n', at) - at - 1));
    std::string cell;
    while (std::getline(line, cell, '|')) cells.push_back(cell.substr(1, cell.size() - 2));
    return cells;
  }

  static kinelab::test::TempDir* out_;
  static int exit_code_;
  static std::string err_;
};
kinelab::test::TempDir* HurdlingReport::out_ = nullptr;
int HurdlingReport::exit_code_ = -1;
std::string HurdlingReport::err_;

TEST_F(HurdlingReport, WritesReportMdAndHtmlListedInRunJson) {
  const std::string run = kinelab::test::read_file(result("run.json"));
  EXPECT_NE(run.find("\"report.md\""), std::string::npos);
  EXPECT_NE(run.find("\"report.html\""), std::string::npos);
  for (const char* heading : {"## The paper's findings", "## Why the thigh's Euler angles swing: gimbal lock",
                              "## Calibration", "## Reconstruction", "## Synchronisation", "## Error against the truth",
                              "## Figures"})
    EXPECT_NE(md().find(heading), std::string::npos) << heading;
}

TEST_F(HurdlingReport, EveryFigureTheRunDrewIsEmbeddedAndNothingIsLinked) {
  const std::string page = html();
  int pictures = 0;
  for (const auto& entry : fs::directory_iterator(out_->path())) {
    if (entry.path().extension() != ".png") continue;
    ++pictures;
    // base64 by Python's own encoder, not the plugin's.
    const auto b64 = kinelab::test::run({kinelab::test::python(), "-c",
                                         "import base64,sys;sys.stdout.write(base64.b64encode(open(sys.argv[1],'rb').read()).decode())",
                                         entry.path().string()});
    ASSERT_EQ(b64.exit_code, 0) << b64.err;
    EXPECT_NE(page.find("src=\"data:image/png;base64," + b64.out + "\""), std::string::npos) << entry.path();
    EXPECT_NE(md().find("](" + entry.path().filename().string() + ")"), std::string::npos) << entry.path();
  }
  EXPECT_EQ(pictures, 6);  // Figs 8 (two views), 9, 10, 11, 12
  EXPECT_EQ(page.find("http:"), std::string::npos);
  EXPECT_EQ(page.find("https:"), std::string::npos);
  const auto sources = attribute_values(page, "src");
  for (const auto& v : sources) EXPECT_EQ(v.rfind("data:", 0), 0u) << v.substr(0, 80);
  EXPECT_EQ(static_cast<int>(sources.size()), pictures);
  for (const auto& v : attribute_values(page, "href")) EXPECT_EQ(v.rfind("#", 0), 0u) << v;
  EXPECT_EQ(page.find("<link"), std::string::npos);
}

TEST_F(HurdlingReport, TheFindingsStandBesideTheValuesOfTheRunsCsv) {
  const double takeoff = event_time("takeoff", "left_toe", 1);
  const std::string text = md();
  auto value = [](double v) { return kinelab::fixed_text(v, 1) + "°"; };
  const auto at_takeoff = row(text, "The knee angle of the takeoff leg is about 160° at takeoff");
  ASSERT_EQ(at_takeoff.size(), 6u) << text;
  EXPECT_EQ(at_takeoff[2], value(series_at("knee_angle", takeoff)));
  EXPECT_EQ(at_takeoff[3], "160.0° ± 10.0°");
  // The smallest knee angle between takeoff and the takeoff leg's touchdown, from series.csv.
  const double touchdown = event_time("touchdown", "left_toe", 2);
  const auto table = read_csv(result("series.csv"));
  const auto tc = table.column("time_s").value(), kc = table.column("knee_angle").value();
  double smallest = 1e9, smallest_at = 0;
  for (std::size_t r = 0; r < table.rows; ++r)
    if (table.at(r, tc) >= takeoff - 1e-9 && table.at(r, tc) <= touchdown + 1e-9 && table.at(r, kc) < smallest)
      smallest = table.at(r, kc), smallest_at = table.at(r, tc);
  const auto later = row(text, "About 0.4 s after takeoff the knee angle is smallest, about 45°");
  ASSERT_EQ(later.size(), 6u);
  EXPECT_EQ(later[2], value(smallest) + " at " + kinelab::fixed_text(smallest_at, 3) + " s (" +
                          kinelab::fixed_text(smallest_at - takeoff, 2) + " s after left:takeoff)");
  const auto rises = row(text, "From then on the knee angle increases to landing");
  ASSERT_EQ(rises.size(), 6u);
  EXPECT_EQ(rises[2], value(series_at("knee_angle", takeoff + 0.4)) + " → " + value(series_at("knee_angle", touchdown)));
  // The verdicts follow from those values and the stated tolerances.
  EXPECT_EQ(at_takeoff[4], std::abs(series_at("knee_angle", takeoff) - 160) <= 10 ? "yes" : "no");
  EXPECT_EQ(later[4], std::abs(smallest - 45) <= 10 && std::abs(smallest_at - (takeoff + 0.4)) <= 0.1 ? "yes" : "no");
  EXPECT_EQ(rises[4], series_at("knee_angle", touchdown) > series_at("knee_angle", takeoff + 0.4) ? "yes" : "no");
  EXPECT_FALSE(row(text, "The thigh's Euler angles vary most between takeoff and landing").empty());
}

TEST_F(HurdlingReport, SyncOffsetsAreThoseOfSyncJson) {
  const std::string sync = kinelab::test::read_file(result("sync.json"));
  std::smatch m;
  ASSERT_TRUE(std::regex_search(sync, m, std::regex(R"re("camera": "right"[^\n]*"offset_frames": ([-0-9.eE]+))re")));
  const std::string text = md();  // the calibration's table has a 'right' row too: look after the heading
  const auto sync_at = text.find("## Synchronisation");
  const auto right = row(text.substr(sync_at), "right");
  ASSERT_GE(right.size(), 4u);
  EXPECT_EQ(right[3], kinelab::fixed_text(std::stod(m[1].str()), 3));
}

TEST_F(HurdlingReport, TheTruthErrorIsTheOneComputedFromPoints3dCsv) {
  const auto got = read_csv(result("points3d.csv"));
  const auto truth = read_csv(kinelab::test::source_dir() / "data/hurdling/truth/points3d.csv");
  std::map<long, std::size_t> truth_rows;
  for (std::size_t r = 0; r < truth.rows; ++r) truth_rows[std::lround(truth.at(r, 1) * 1e4)] = r;
  const std::string text = md().substr(md().find("## Error against the truth"));
  for (const std::string lm : {"left_toe", "left_knee", "head"}) {
    double sum = 0;
    int n = 0;
    const auto gx = got.column(lm + "_X").value(), tx = truth.column(lm + "_X").value();
    for (std::size_t r = 0; r < got.rows; ++r) {
      const auto it = truth_rows.find(std::lround(got.at(r, got.column("time_s").value()) * 1e4));
      if (it == truth_rows.end() || std::isnan(got.at(r, gx))) continue;
      double d2 = 0;
      for (int a = 0; a < 3; ++a) d2 += std::pow(got.at(r, gx + a) - truth.at(it->second, tx + a), 2);
      sum += d2;
      ++n;
    }
    const auto cells = row(text, lm);
    ASSERT_EQ(cells.size(), 2u) << lm;
    // points3d.csv holds 6 decimals (1 µm): the report's 0.1 mm rounding decides, at most one step off.
    EXPECT_NEAR(std::stod(cells[1]), 1000 * std::sqrt(sum / n), 0.1 + 1e-9) << lm;
  }
}

// Headless Chromium on the page: a screenshot with content, the view drawn and, at #play,
// moving (the status element the script updates, read from the DOM after 3 s of virtual
// time), and nothing on the console.
TEST_F(HurdlingReport, ChromiumDrawsThePageAndTheStickViewMovesWhenPlayed) {
  ASSERT_TRUE(fs::exists(KINELAB_CHROMIUM)) << "chromium (Debian) is needed: scripts/setup --test installs it";
  const std::string url = "file://" + result("report.html").string();
  const std::vector<std::string> common{KINELAB_CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu",
                                        "--no-first-run", "--user-data-dir=" + (out_->path() / "chromium").string(),
                                        "--enable-logging=stderr", "--v=0"};
  auto chromium = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = common;
    args.insert(args.end(), extra.begin(), extra.end());
    return kinelab::test::run(args);
  };
  const auto still = chromium({"--dump-dom", "--virtual-time-budget=3000", url});
  ASSERT_EQ(still.exit_code, 0) << still.err;
  const auto played = chromium({"--dump-dom", "--virtual-time-budget=3000", url + "#play"});
  ASSERT_EQ(played.exit_code, 0) << played.err;
  auto status = [](const std::string& dom, const std::string& attribute) {
    const auto at = dom.find("id=\"stick-status\"");
    if (at == std::string::npos) return -1;
    const std::string tag = dom.substr(at, dom.find('>', at) - at);
    const auto value = tag.find(attribute + "=\"");
    return value == std::string::npos ? -1 : std::stoi(tag.substr(value + attribute.size() + 2));
  };
  const int links = status(still.out, "data-lines");
  EXPECT_GE(links, 10) << "the stick figure was not drawn: " << still.out.substr(0, 400);
  EXPECT_EQ(status(still.out, "data-frame"), 0);
  EXPECT_GT(status(played.out, "data-frame"), 10) << "the view did not move when played";
  for (const auto* r : {&still, &played}) {
    EXPECT_EQ(r->err.find("CONSOLE"), std::string::npos) << r->err;  // console messages (errors included)
    EXPECT_EQ(r->err.find("Uncaught"), std::string::npos) << r->err;
  }
  const fs::path shot = out_->path() / "screenshot.png";
  const auto s = chromium({"--screenshot=" + shot.string(), "--window-size=1280,2400", "--virtual-time-budget=2000", url});
  ASSERT_EQ(s.exit_code, 0) << s.err;
  // Not blank: many distinct colours (text, tables, the canvas's sides) and a spread of grey levels.
  const auto stats = kinelab::test::run({kinelab::test::python(), "-c",
                                         "import cv2,sys,numpy as np\n"
                                         "im=cv2.imread(sys.argv[1]);assert im is not None\n"
                                         "print(len(np.unique(im.reshape(-1,3),axis=0)), float(im.std()))",
                                         shot.string()});
  ASSERT_EQ(stats.exit_code, 0) << stats.err;
  std::istringstream in(stats.out);
  int colours = 0;
  double spread = 0;
  in >> colours >> spread;
  EXPECT_GT(colours, 50) << stats.out;
  EXPECT_GT(spread, 5.0) << stats.out;
}

}  // namespace

// The coach's table in the report is the run's coach_series.csv (export_coach), measure by
// measure: the unit from coach_series.json, the value rounded as the report rounds it (the
// decimals the row shows: parsing the shown text back, it is within half its last digit of
// the CSV's value), and the "how it was found" text the same as the JSON's description.
TEST_F(HurdlingReport, TheCoachsTableIsTheRunsCoachSeriesCsv) {
  const auto table = read_csv(result("coach_series.csv"));
  ASSERT_EQ(table.rows, 1u);
  const std::string text = md();
  ASSERT_NE(text.find("## The coach's numbers"), std::string::npos);
  const std::string json = kinelab::test::read_file(result("coach_series.json"));
  int measures = 0;
  for (std::size_t c = 0; c < table.columns; ++c) {
    const std::string& name = table.names()[c];
    if (name == "frame" || name == "time_s") continue;
    ++measures;
    const auto cells = row(text, name);
    ASSERT_EQ(cells.size(), 4u) << name << " is not a row of the report's coach table";
    const std::string& shown = cells[1];
    const auto point = shown.find('.');
    const int decimals = point == std::string::npos ? 0 : static_cast<int>(shown.size() - point - 1);
    EXPECT_NEAR(std::stod(shown), table.at(0, c), 0.5 * std::pow(10.0, -decimals) + 1e-12) << name << ": " << shown;
    EXPECT_NE(json.find("\"" + cells[2] + "\""), std::string::npos) << name << ": unit " << cells[2] << " not in coach_series.json";
    EXPECT_FALSE(cells[3].empty()) << name;
  }
  // The stock config's coach stage: 5 times, 2 distances, 3 centre-of-mass heights, 4
  // velocities, 5 knee and 4 hip angles (docs/coach-numbers.md).
  EXPECT_EQ(measures, 23);
}

namespace {

// The thigh's orientation row: the rotation between the computed and the true X–Y–x frame,
// recomputed here with scipy (Rotation.from_euler("XYX"), an independent implementation of
// the paper's sequence) from series.csv and the truth. The report prints 0.1° steps, so the
// two agree within half a step (plus series.csv's own rounding, far smaller).
TEST_F(HurdlingReport, TheThighOrientationErrorIsScipysRotationBetweenTheFrames) {
  const std::string script = R"(
import csv, sys, numpy as np
from scipy.spatial.transform import Rotation as R
def table(p):
    rows = list(csv.reader(open(p)))
    return rows[0], {round(float(r[rows[0].index('time_s')]) * 1e4): r for r in rows[1:]}
num = lambda x: float(x) if x.strip() else float('nan')  # an empty cell is a missing sample
h, got = table(sys.argv[1]); th, want = table(sys.argv[2])
names = ['thigh_theta', 'thigh_psi', 'thigh_phi']
err = []
for k, w in want.items():
    g = got.get(k)
    if g is None: continue
    a = [num(g[h.index(n)]) for n in names]; b = [num(w[th.index(n)]) for n in names]
    if any(np.isnan(a)) or any(np.isnan(b)): continue
    err.append(np.degrees((R.from_euler('XYX', a, degrees=True).inv() * R.from_euler('XYX', b, degrees=True)).magnitude()))
err = np.array(err)
print(len(err), np.sqrt(np.mean(err ** 2)), err.max())
)";
  const auto py = kinelab::test::run({kinelab::test::python(), "-c", script, result("series.csv").string(),
                                      (kinelab::test::source_dir() / "data/hurdling/truth/thigh_euler.csv").string()});
  ASSERT_EQ(py.exit_code, 0) << py.err;
  std::istringstream in(py.out);
  std::size_t n = 0;
  double rmse = NAN, largest = NAN;
  in >> n >> rmse >> largest;
  ASSERT_GT(n, 100u);
  const std::string text = md().substr(md().find("## Error against the truth"));
  const auto cells = row(text, "thigh orientation (X–Y–x frame)");
  ASSERT_EQ(cells.size(), 5u) << text;
  EXPECT_EQ(std::stoul(cells[2]), n);
  EXPECT_NEAR(std::stod(cells[3]), rmse, 0.05 + 1e-6);     // "2.1°": stod stops at the degree sign
  EXPECT_NEAR(std::stod(cells[4]), largest, 0.05 + 1e-6);
  // The per-angle rows read tens of degrees for the same frames: the orientation row is the
  // one that says the frames are right (HurdlingPipeline.ThighEulerAnglesFollowTheTruth).
  EXPECT_LT(rmse, 5.0);
}

}  // namespace

namespace {

// The charts' event marks carry the event's own name ("right_touchdown"), not the report's
// reference syntax ("right:right_touchdown#1"), which is for configs.
TEST_F(HurdlingReport, ChartEventMarksAreLabelledWithTheEventsNames) {
  const std::string page = html();
  EXPECT_NE(page.find(">right_touchdown</text>"), std::string::npos);
  EXPECT_NE(page.find(">takeoff</text>"), std::string::npos);
  EXPECT_EQ(page.find("touchdown#1</text>"), std::string::npos);
  EXPECT_EQ(page.find(">left:takeoff"), std::string::npos);
}

}  // namespace
