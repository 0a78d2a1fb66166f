// Where `kinelab run` writes: out/<name>/ in the current folder by default, --out
// otherwise; no temporary files left; never over an input; inputs never modified.
#include <gtest/gtest.h>

#include "host_test_helpers.hpp"

namespace {

namespace fs = std::filesystem;
namespace th = kinelab::test::host;
using kinelab::test::read_file;
using kinelab::test::TempDir;
using kinelab::test::write_file;

const std::string kPipeline =
    "kinelab: 1\n"
    "name: outputs\n"
    "stages:\n"
    "  - {id: src, use: fixture.points3d, with: {file: data/input.csv}}\n"
    "  - {id: out, use: fixture.exporter, inputs: [src], with: {what: points, file: points.csv}}\n";

/// Names under `dir` that look like the host's temporary files (".<name>.tmp-<pid>-<n>").
std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& f : th::files_under(dir)) {
    const auto name = fs::path(f).filename().string();
    if (name.front() == '.' && name.find(".tmp-") != std::string::npos) out.push_back(f);
  }
  return out;
}

TEST(HostRunOutput, DefaultFolderIsOutNameInTheCurrentFolder) {
  TempDir project, cwd;
  write_file(project / "p.yaml", kPipeline);
  write_file(project / "data/input.csv", "x\n");
  const auto r = th::kinelab_in(cwd.path(), {"run", (project / "p.yaml").string()}, th::plugin_env({th::fixture_dir("good")}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(th::files_under(cwd.path()), (std::vector<std::string>{"out/outputs/points.csv", "out/outputs/run.json",
                                                                    "out/outputs/run.log"}));
  EXPECT_FALSE(fs::exists(project / "out")) << "the default is relative to the current folder, not to the config";
  const auto lines = th::lines_of(r.out);
  ASSERT_FALSE(lines.empty());
  const std::string tail = " s; results in " + th::canonical_text(cwd / "out/outputs");
  EXPECT_EQ(lines[0].rfind("done in ", 0), 0u) << lines[0];
  EXPECT_TRUE(lines[0].size() > tail.size() && lines[0].compare(lines[0].size() - tail.size(), tail.size(), tail) == 0)
      << lines[0];
}

TEST(HostRunOutput, OutOptionChoosesTheFolderAndCreatesParents) {
  TempDir project, cwd;
  write_file(project / "p.yaml", kPipeline);
  write_file(project / "data/input.csv", "x\n");
  const auto r = th::kinelab_in(cwd.path(), {"run", (project / "p.yaml").string(), "--out", "deep/er/results"},
                                th::plugin_env({th::fixture_dir("good")}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(th::files_under(cwd / "deep/er/results"), (std::vector<std::string>{"points.csv", "run.json", "run.log"}));
  EXPECT_FALSE(fs::exists(cwd / "out"));
  // Running again into the same folder replaces the files.
  const auto again = th::kinelab_in(cwd.path(), {"run", (project / "p.yaml").string(), "--out", "deep/er/results",
                                                 "--set", "src.frames=2"},
                                    th::plugin_env({th::fixture_dir("good")}));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(th::lines_of(read_file(cwd / "deep/er/results/points.csv")).size(), 3u);  // header + 2 frames
  EXPECT_TRUE(temporaries(cwd.path()).empty());
}

TEST(HostRunOutput, NoTemporaryFilesAreLeftEvenWhenAWriterFails) {
  TempDir dir;
  write_file(dir / "p.yaml",
             "kinelab: 1\nname: partial\nstages:\n"
             "  - {id: src, use: fixture.points3d}\n"
             "  - {id: draw, use: fixture.renderer, inputs: [src]}\n"
             "  - {id: boom, use: fixture.fail, inputs: [src], with: {error: partial_write, message: disk on fire}}\n");
  const auto r = th::cli({"run", (dir / "p.yaml").string(), "--out", (dir / "out").string()},
                             th::plugin_env({th::fixture_dir("good")}));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(th::has_line(r.err, "kinelab: error: stage 'boom' (fixture.fail) failed: kinelab::DataError: disk on fire")) << r.err;
  EXPECT_EQ(th::files_under(dir / "out"), (std::vector<std::string>{"run.json", "run.log", "stick.svg"}));
  EXPECT_TRUE(temporaries(dir / "out").empty());
  EXPECT_FALSE(fs::exists(dir / "out/partial.csv"));
}

struct Overwrite {
  std::string target;  ///< what the exporter's `file` names (relative to --out = the config folder)
  std::string input;   ///< the input file that would be overwritten
};

TEST(HostRunOutput, RefusesToWriteOverAnInput) {
  // --out is the config's folder; the exporter names, in turn, a path parameter's file,
  // the config itself and the body model.
  for (const Overwrite& c : std::vector<Overwrite>{{"data/input.csv", "data/input.csv"}, {"p.yaml", "p.yaml"},
                                                   {"models/tiny.yaml", "models/tiny.yaml"}}) {
    SCOPED_TRACE(c.target);
    TempDir dir;
    write_file(dir / "p.yaml", "kinelab: 1\nname: overwrite\nmodel: models/tiny.yaml\n" + kPipeline.substr(kPipeline.find("stages:")));
    write_file(dir / "data/input.csv", "time,x\n0,1\n");
    write_file(dir / "models/tiny.yaml", "name: tiny\nlandmarks: [hip, knee, ankle]\n");
    const std::string before = read_file(dir / c.input);
    const std::string hash_before = th::sha256sum(dir / c.input);
    const auto r = th::cli({"run", (dir / "p.yaml").string(), "--out", dir.path().string(), "--set", "out.file=" + c.target},
                               th::plugin_env({th::fixture_dir("good")}));
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_TRUE(th::has_line(r.err, "kinelab: error: stage 'out' (fixture.exporter) failed: kinelab::Error: refusing to write " +
                                        th::canonical_text(dir / c.input) +
                                        ": it is an input of this run; choose another --out folder"))
        << r.err;
    EXPECT_EQ(read_file(dir / c.input), before);  // byte for byte
    EXPECT_EQ(th::sha256sum(dir / c.input), hash_before);
    EXPECT_TRUE(temporaries(dir.path()).empty());
    EXPECT_EQ(th::flatten_json_file(dir / "run.json").at("status"), "failed");
  }
}

TEST(HostRunOutput, ArtifactNamesCannotLeaveTheOutputFolder) {
  TempDir dir;
  write_file(dir / "p.yaml", kPipeline);
  write_file(dir / "data/input.csv", "x\n");
  const auto r = th::cli({"run", (dir / "p.yaml").string(), "--out", (dir / "out").string(), "--set",
                              "out.file=../escaped.csv"},
                             th::plugin_env({th::fixture_dir("good")}));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(th::has_line(r.err, "kinelab: error: stage 'out' (fixture.exporter) failed: kinelab::Error: artifact name '../escaped.csv' "
                                  "must not leave the output folder ('..')"))
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "escaped.csv"));
}

TEST(HostRunOutput, InputsAreNeverModified) {
  TempDir dir;
  write_file(dir / "p.yaml",
             "kinelab: 1\nname: untouched\nmodel: models/tiny.yaml\nstages:\n"
             "  - {id: src, use: fixture.points3d, with: {file: data/input.csv}}\n"
             "  - {id: out, use: fixture.exporter, inputs: [src], with: {what: points}}\n");
  write_file(dir / "data/input.csv", "time,x\n0,1\n");
  write_file(dir / "models/tiny.yaml", "name: tiny\nlandmarks: [hip, knee, ankle]\n");
  std::map<std::string, std::pair<std::string, fs::file_time_type>> before;
  for (const auto& f : th::files_under(dir.path()))
    before[f] = {th::sha256sum(dir / f), fs::last_write_time(dir / f)};
  const auto r = th::cli({"run", (dir / "p.yaml").string(), "--out", (dir / "out").string()},
                             th::plugin_env({th::fixture_dir("good")}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& [f, state] : before) {
    EXPECT_EQ(th::sha256sum(dir / f), state.first) << f;
    EXPECT_EQ(fs::last_write_time(dir / f), state.second) << f;
  }
}

TEST(HostRunOutput, OutputFolderHoldingAnInputRunJsonIsRefused) {
  TempDir dir;
  write_file(dir / "p.yaml", kPipeline);
  write_file(dir / "data/input.csv", "x\n");
  write_file(dir / "prev/run.json", "{\"from\": \"an earlier run\"}\n");
  const auto r = th::cli({"run", (dir / "p.yaml").string(), "--out", (dir / "prev").string(), "--set",
                              "src.file=prev/run.json"},
                             th::plugin_env({th::fixture_dir("good")}));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(th::has_line(r.err, "kinelab: error: refusing to use " + th::canonical_text(dir / "prev") +
                                      " as the output folder: its run.json is an input of this run"))
      << r.err;
  EXPECT_EQ(read_file(dir / "prev/run.json"), "{\"from\": \"an earlier run\"}\n");
}

}  // namespace
