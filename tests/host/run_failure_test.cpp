// A stage that throws: exit status 1, "stage '<id>' (<plugin>) failed: <C++ type>: <message>"
// printed once, later stages not run, run.json written with status "failed" and the type.
#include <gtest/gtest.h>

#include "host_test_helpers.hpp"

namespace {

namespace fs = std::filesystem;
namespace th = kinelab::test::host;
using kinelab::test::TempDir;
using kinelab::test::write_file;

const std::string kPipeline =
    "kinelab: 1\n"
    "name: failing\n"
    "stages:\n"
    "  - {id: src, use: fixture.points3d}\n"
    "  - {id: boom, use: fixture.fail, inputs: [src]}\n"
    "  - {id: after, use: fixture.exporter, inputs: [src], with: {what: points}}\n";

struct Failure {
  std::string error;    ///< fixture.fail's `error`
  std::string type;     ///< the demangled C++ type the host reports
  std::string message;  ///< the exception's message
};

void PrintTo(const Failure& f, std::ostream* os) { *os << f.error; }

class HostRunFailure : public ::testing::TestWithParam<Failure> {};

TEST_P(HostRunFailure, StageFailureIsReportedWithIdAndPlugin) {
  const Failure& f = GetParam();
  TempDir dir;
  write_file(dir / "p.yaml", kPipeline);
  const auto r = th::cli({"run", (dir / "p.yaml").string(), "--out", (dir / "out").string(), "--set",
                              "boom.error=" + f.error, "--set", "boom.message=it broke"},
                             th::plugin_env({th::fixture_dir("good")}));
  const std::string expected = "stage 'boom' (fixture.fail) failed: " + f.type + ": " + f.message;
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(th::has_line(r.err, "kinelab: error: " + expected)) << r.err;
  // Once: not also as a log line on the terminal.
  std::size_t mentions = 0;
  for (const auto& line : th::lines_of(r.err)) mentions += line.find(f.message) != std::string::npos;
  EXPECT_EQ(mentions, 1u) << r.err;
  EXPECT_EQ(r.out, "");

  const auto rec = th::flatten_json_file(dir / "out/run.json");
  EXPECT_EQ(rec.at("status"), "failed");
  EXPECT_EQ(rec.at("error"), expected);
  ASSERT_EQ(rec.at("stages.#"), "2");  // 'after' never ran
  EXPECT_EQ(rec.at("stages.0.id"), "src");
  EXPECT_EQ(rec.at("stages.0.status"), "ok");
  EXPECT_EQ(rec.at("stages.1.id"), "boom");
  EXPECT_EQ(rec.at("stages.1.status"), "failed");
  EXPECT_EQ(rec.at("stages.1.error"), f.message);
  EXPECT_EQ(rec.at("stages.1.error_type"), f.type);
  EXPECT_GE(std::stod(rec.at("stages.1.duration_s")), 0.0);
  EXPECT_FALSE(fs::exists(dir / "out/points.csv"));
  // The log holds the error too.
  EXPECT_NE(kinelab::test::read_file(dir / "out/run.log").find(expected), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(HostThrows, HostRunFailure,
                         ::testing::Values(Failure{"runtime_error", "std::runtime_error", "it broke"},
                                           Failure{"data_error", "kinelab::DataError", "fixture.csv:17: it broke"},
                                           Failure{"out_of_range", "std::out_of_range",
                                                   "vector::_M_range_check: __n (which is 3) >= this->size() (which is 0)"},
                                           Failure{"non_standard", "int", "a non-standard exception was thrown"},
                                           Failure{"partial_write", "kinelab::DataError", "it broke"}),
                         [](const ::testing::TestParamInfo<Failure>& info) { return info.param.error; });

TEST(HostRunFailureData, DataErrorFromARealCheckNamesTheStage) {
  // fixture.metric throws DataError when the landmark is not in the points (no model to
  // catch it at validation time).
  TempDir dir;
  write_file(dir / "p.yaml",
             "kinelab: 1\nname: data\nstages:\n"
             "  - {id: src, use: fixture.points3d}\n"
             "  - {id: toe, use: fixture.metric, inputs: [src], with: {landmark: toe}}\n");
  const auto v = th::cli({"validate", (dir / "p.yaml").string()}, th::plugin_env({th::fixture_dir("good")}));
  EXPECT_EQ(v.exit_code, 0) << v.err;
  const auto r = th::cli({"run", (dir / "p.yaml").string(), "--out", (dir / "out").string()},
                             th::plugin_env({th::fixture_dir("good")}));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(th::has_line(r.err,
                           "kinelab: error: stage 'toe' (fixture.metric) failed: kinelab::DataError: landmark 'toe' is not in the 3D points"))
      << r.err;
}

}  // namespace
