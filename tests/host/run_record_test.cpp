// run.json: versions, the config's SHA-256 (checked with sha256sum), stages with timings
// and parameters (including --set overrides), artifacts with their sizes and hashes.
#include <gtest/gtest.h>

#include <regex>

#include <kinelab/sdk_version.hpp>

#include "host_test_helpers.hpp"

namespace {

namespace fs = std::filesystem;
namespace th = kinelab::test::host;
using kinelab::test::TempDir;
using kinelab::test::write_file;

const std::string kPipeline =
    "kinelab: 1\n"
    "name: recorded\n"
    "# a comment: hashed with the rest of the bytes\n"
    "model: tiny.yaml\n"
    "stages:\n"
    "  - {id: src, use: fixture.points3d, with: {frames: 4, file: input.csv}}\n"
    "  - {id: hipx, use: fixture.metric, inputs: [src], with: {landmark: hip}}\n"
    "  - {id: table, use: fixture.exporter, inputs: [hipx], with: {file: tables/hip.csv}}\n"
    "  - {id: draw, use: fixture.renderer, inputs: [src]}\n";

class HostRunRecord : public ::testing::Test {
 protected:
  void SetUp() override {
    write_file(dir_ / "p.yaml", kPipeline);
    write_file(dir_ / "tiny.yaml", "name: tiny\nlandmarks: [hip, knee, ankle]\n");
    write_file(dir_ / "input.csv", "a,b\n1,2\n");
    result_ = th::cli({"run", (dir_ / "p.yaml").string(), "--out", (dir_ / "out").string(), "--set", "src.frames=6"},
                          th::plugin_env({th::fixture_dir("good")}));
    ASSERT_EQ(result_.exit_code, 0) << result_.err;
    record_ = th::flatten_json_file(dir_ / "out/run.json");
  }
  const std::string& at(const std::string& key) const {
    static const std::string missing = "<missing>";
    auto it = record_.find(key);
    return it == record_.end() ? missing : it->second;
  }
  TempDir dir_;
  kinelab::test::CommandResult result_;
  std::map<std::string, std::string> record_;
};

TEST_F(HostRunRecord, VersionsStatusAndConfig) {
  EXPECT_EQ(at("kinelab_version"), KINELAB_SDK_VERSION_STRING);
  EXPECT_EQ(at("sdk_abi").rfind("SDK " KINELAB_SDK_VERSION_STRING ", ", 0), 0u) << at("sdk_abi");
  EXPECT_EQ(at("status"), "ok");
  EXPECT_EQ(record_.count("error"), 0u);
  EXPECT_EQ(at("config.file"), th::canonical_text(dir_ / "p.yaml"));
  EXPECT_EQ(at("config.name"), "recorded");
  EXPECT_EQ(at("config.sha256"), th::sha256sum(dir_ / "p.yaml"));
  EXPECT_EQ(at("model.file"), th::canonical_text(dir_ / "tiny.yaml"));
  EXPECT_EQ(at("model.sha256"), th::sha256sum(dir_ / "tiny.yaml"));
  // "2026-12-13T05:17:59Z"
  EXPECT_TRUE(std::regex_match(at("started_utc"), std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)"))) << at("started_utc");
  EXPECT_GE(std::stod(at("duration_s")), 0.0);
}

TEST_F(HostRunRecord, StagesInRunOrderWithTimingsAndParams) {
  ASSERT_EQ(at("stages.#"), "4");
  const std::vector<std::pair<std::string, std::string>> stages{
      {"src", "fixture.points3d"}, {"hipx", "fixture.metric"}, {"table", "fixture.exporter"}, {"draw", "fixture.renderer"}};
  double sum_s = 0.0;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const std::string p = "stages." + std::to_string(i) + ".";
    EXPECT_EQ(at(p + "id"), stages[i].first);
    EXPECT_EQ(at(p + "plugin"), stages[i].second);
    EXPECT_EQ(at(p + "plugin_version"), "1.0.0");
    EXPECT_EQ(at(p + "status"), "ok");
    const double d = std::stod(at(p + "duration_s"));
    EXPECT_GE(d, 0.0);
    sum_s += d;
  }
  EXPECT_LE(sum_s, std::stod(at("duration_s")));
  EXPECT_EQ(at("stages.0.library"), th::fixture_library("good", "points3d").string());
  // Parameters as the stage received them: the --set override, defaults, resolved paths.
  EXPECT_EQ(at("stages.0.params.frames"), "6");
  EXPECT_EQ(at("stages.0.params.fps"), "100");
  EXPECT_EQ(at("stages.0.params.file"), th::canonical_text(dir_ / "input.csv"));
  // Parameters keep their types in run.json: a list stays a list.
  EXPECT_EQ(at("stages.0.params.landmarks.0"), "hip");
  EXPECT_EQ(at("stages.0.params.landmarks.1"), "knee");
  EXPECT_EQ(at("stages.0.params.landmarks.2"), "ankle");
  EXPECT_EQ(at("stages.1.params.axis"), "x");
  EXPECT_EQ(at("stages.0.outputs.0"), "points: Points3D: 6 frames x 3 landmarks at 100 Hz");
  EXPECT_EQ(at("stages.1.outputs.0"), "series: Series: 1 series x 6 samples at 100 Hz");
  EXPECT_EQ(at("stages.2.outputs.#"), "0");
}

TEST_F(HostRunRecord, ArtifactsWithBytesAndSha256) {
  const std::vector<std::pair<std::string, std::string>> expected{
      {"tables/hip.csv", "table"}, {"stick.svg", "draw"}, {"run.log", ""}};
  ASSERT_EQ(at("artifacts.#"), std::to_string(expected.size()));
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const std::string p = "artifacts." + std::to_string(i) + ".";
    EXPECT_EQ(at(p + "path"), expected[i].first);
    EXPECT_EQ(at(p + "stage"), expected[i].second);
    const fs::path file = dir_ / "out" / expected[i].first;
    ASSERT_TRUE(fs::is_regular_file(file)) << file;
    EXPECT_EQ(at(p + "bytes"), std::to_string(fs::file_size(file)));
    EXPECT_EQ(at(p + "sha256"), th::sha256sum(file));
  }
  EXPECT_EQ(at("artifacts.0.description"), "series as CSV");
  // The CLI lists what it wrote.
  EXPECT_TRUE(th::has_line(result_.out, "  tables/hip.csv")) << result_.out;
  EXPECT_TRUE(th::has_line(result_.out, "  run.json")) << result_.out;
}

TEST_F(HostRunRecord, RunLogHoldsTheStageMessages) {
  const std::string log = kinelab::test::read_file(dir_ / "out/run.log");
  EXPECT_NE(log.find("stage 'hipx' (fixture.metric) ..."), std::string::npos) << log;
  // The stage's own log line, prefixed with its id by the host's logger.
  EXPECT_NE(log.find("[src] read 8 bytes from " + th::canonical_text(dir_ / "input.csv")), std::string::npos) << log;
}

}  // namespace
