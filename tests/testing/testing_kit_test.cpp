// The testing kit (kinelab/testing.hpp): a plugin loaded by path with the host's ABI check,
// params checked and defaulted by the host's own code (messages compared with the CLI's),
// inputs by port, typed outputs, atomic artifacts, progress, log, threads and stop.
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include <kinelab/testing.hpp>

#include "support/test_support.hpp"

namespace {

namespace kt = kinelab::testing;
using kinelab::Value;

kt::PluginUnderTest kit() { return kt::PluginUnderTest::load(KIT_FIXTURE_LIBRARY); }

std::shared_ptr<kinelab::Points3D> points(Eigen::Index frames) {
  auto p = std::make_shared<kinelab::Points3D>();
  p->landmarks = {"a"};
  p->fps = 100.0;
  p->resize_missing(frames);
  return p;
}

// The message the kit's ParamError carries for `params`.
std::string kit_param_error(const kt::ParamValues& params) {
  try {
    kit().params(params);
  } catch (const kinelab::ParamError& e) {
    return e.what();
  }
  return "no ParamError";
}

// The error lines `kinelab validate` prints for a config whose stage uses fixture.kit with
// `with`, each without its "FILE:LINE:COL: error: " prefix.
std::vector<std::string> host_errors(const std::string& with) {
  kinelab::test::TempDir dir;
  kinelab::test::write_file(dir / "kit.yaml", "kinelab: 1\nname: kit\nplugin_paths: [" + std::string(KIT_FIXTURE_DIR) +
                                                  "]\nstages:\n  - id: test\n    use: fixture.kit\n    with: " + with + "\n");
  const auto r = kinelab::test::run_kinelab({"validate", (dir / "kit.yaml").string()}, {"KINELAB_PLUGIN_PATH="});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  std::vector<std::string> errors;
  std::size_t start = 0;
  while (start < r.err.size()) {
    const auto end = r.err.find('\n', start);
    const std::string line = r.err.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (const auto at = line.find(": error: "); at != std::string::npos) errors.push_back(line.substr(at + 9));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return errors;
}

TEST(TestingKit, FillsDefaultsAndResolvesPathsAsTheHostDoes) {
  const auto plugin = kit();
  EXPECT_EQ(plugin.info().name, "fixture.kit");
  const kinelab::Params p = plugin.params({{"count", 3}}, "/labs/trial");
  EXPECT_EQ(p.integer("count"), 3);
  EXPECT_EQ(p.string("label"), "kit");
  EXPECT_EQ(p.string("mode"), "fast");
  EXPECT_FALSE(p.boolean("write"));
  EXPECT_FALSE(p.has("notes"));  // optional without default: absent, as the host hands it
  // A null value of an optional parameter means "the default", as in a config's `label:`.
  EXPECT_EQ(plugin.params({{"count", 3}, {"label", Value()}}).string("label"), "kit");
  // Relative paths are made absolute against the config folder.
  EXPECT_EQ(plugin.params({{"count", 3}, {"notes", "raw/../notes.txt"}}, "/labs/trial").path("notes"),
            std::filesystem::path("/labs/trial/notes.txt"));
}

TEST(TestingKit, RefusesBadParamsWithTheHostsMessages) {
  // Each case: what the kit says equals what `kinelab validate` prints after FILE:LINE:COL.
  const std::vector<std::pair<kt::ParamValues, std::string>> cases{
      {{{"count", 0}}, "{count: 0}"},                          // out of range
      {{{"count", 2.5}}, "{count: 2.5}"},                      // not an integer
      {{{"count", 2}, {"mode", "slow"}}, "{count: 2, mode: slow}"},  // not a choice
      {{{"count", 2}, {"zzzzzz", 1}}, "{count: 2, zzzzzz: 1}"},      // unknown (nothing close to suggest)
      {{{"label", "x"}}, "{label: x}"},                        // a required one missing
  };
  for (const auto& [params, yaml] : cases) {
    const std::string kit_message = kit_param_error(params);
    const auto host = host_errors(yaml);
    ASSERT_EQ(host.size(), 1u) << yaml;
    EXPECT_EQ(kit_message, host[0]) << yaml;
  }
  EXPECT_EQ(kit_param_error({{"count", 0}}), "parameter 'count' of fixture.kit: value 0 is out of range [1, 1000]");
  // create() refuses what the plugin refuses, as ParamError naming the parameter.
  try {
    kit().create({{"count", 1}, {"label", ""}});
    ADD_FAILURE() << "no ParamError";
  } catch (const kinelab::ParamError& e) {
    EXPECT_EQ(e.param(), "label");
  }
}

TEST(TestingKit, RefusesAnAbiMismatchedLibraryBeforeCallingIt) {
  // The fixture's record says SDK major + 1 and its factory aborts the process: reaching
  // the catch proves the record was checked first.
  kinelab::AbiRecord wrong = kinelab::current_abi_record();
  wrong.sdk_major += 1;
  const std::string expected = kinelab::abi_mismatch(wrong, kinelab::current_abi_record()).value();
  try {
    kt::PluginUnderTest::load(KIT_WRONG_ABI_LIBRARY);
    ADD_FAILURE() << "loaded";
  } catch (const kt::LoadError& e) {
    EXPECT_EQ(e.reason(), expected);
    EXPECT_NE(std::string(e.what()).find("kinelab-host_fixture_wrong_abi.so: "), std::string::npos) << e.what();
  }
  EXPECT_THROW(kt::PluginUnderTest::load("/nonexistent/kinelab-x.so"), kt::LoadError);
}

TEST(TestingKit, RoutesInputsByPortAndGivesTypedOutputs) {
  const auto r = kit().run({{"count", 2}}, {{"reference", points(7)}, {"points", points(3)}});
  EXPECT_EQ(r.column("points_frames")[0], 3.0);
  EXPECT_EQ(r.column("reference_frames")[0], 7.0);
  EXPECT_EQ(r.one<kinelab::SeriesSet>("series")->series.size(), 3u);
  EXPECT_EQ(r.all<kinelab::Points3D>("series").size(), 0u);
  EXPECT_THROW(r.one<kinelab::Points3D>("series"), kinelab::Error);
  EXPECT_THROW(r.column("nope"), kinelab::Error);
  const auto none = kit().run({{"count", 1}}, {});
  EXPECT_EQ(none.column("points_frames")[0], -1.0);
}

TEST(TestingKit, RecordsLogProgressAndThreadsAndStopsWhenAsked) {
  kt::TestContext ctx({}, 3);
  ctx.set_stage_id("counting");
  const auto r = kit().run({{"count", 4}}, {}, ctx);
  ASSERT_EQ(r.progress.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(r.progress[i].fraction, static_cast<double>(i + 1) / 4.0);
    EXPECT_EQ(r.progress[i].text, "step " + std::to_string(i + 1));
  }
  EXPECT_TRUE(r.logged(kinelab::LogLevel::info, "kit: 4 steps with 3 threads, stage counting"));
  EXPECT_FALSE(r.logged(kinelab::LogLevel::warn, "stopped"));
  EXPECT_EQ(r.column("steps")[0], 4.0);

  // The stop flag set from a progress callback (as a signal would set it mid-run).
  kt::TestContext stopping;
  stopping.on_progress([&](double fraction, std::string_view) {
    if (fraction >= 0.3) stopping.request_stop();
  });
  EXPECT_FALSE(stopping.stop_requested());
  const auto s = kit().run({{"count", 10}, {"label", "s"}}, {}, stopping);
  EXPECT_TRUE(stopping.stop_requested());
  EXPECT_EQ(s.column("steps")[0], 3.0);
  EXPECT_EQ(s.progress.size(), 3u);
  EXPECT_TRUE(s.logged(kinelab::LogLevel::warn, "s: stopped after 3 steps"));
  EXPECT_EQ(stopping.log_lines().size(), 2u);
  EXPECT_FALSE(stopping.display_available());
  stopping.set_display_available(true);
  EXPECT_TRUE(stopping.display_available());
}

// A plugin given as an object: its stage writes one artifact and, while writing, records
// what the output folder holds, so the test sees the temporary file and no target yet.
class WatchingStage final : public kinelab::Stage {
 public:
  WatchingStage(std::string name, bool fail) : name_(std::move(name)), fail_(fail) {}
  kinelab::Outputs run(const kinelab::Inputs&, kinelab::StageContext& ctx) override {
    ctx.write_artifact(name_, "watched", [&](std::ostream& out) {
      out << "first line\n";
      out.flush();
      const auto target = std::filesystem::path(dynamic_cast<kt::TestContext&>(ctx).output_dir()) / name_;
      for (const auto& e : std::filesystem::recursive_directory_iterator(target.parent_path()))
        seen.insert(e.path().filename().string());
      target_existed = std::filesystem::exists(target);
      if (fail_) throw kinelab::DataError("writer failed");
    });
    return {};
  }
  static inline std::set<std::string> seen;
  static inline bool target_existed = true;

 private:
  std::string name_;
  bool fail_;
};

class WatchingPlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    static const kinelab::PluginInfo info{.name = "fixture.watching", .kind = kinelab::PluginKind::exporter,
                                          .version = "1.0.0", .summary = "writes one artifact", .doc = "",
                                          .inputs = {}, .outputs = {},
                                          .params = {kinelab::ParamSpec::string("name", "artifact").def("out/a.csv"),
                                                     kinelab::ParamSpec::boolean("fail", "throw while writing").def(false),
                                                     kinelab::ParamSpec::path("input", "a file the run reads")}};
    return info;
  }
  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& p, const kinelab::StageSetup&) const override {
    return std::make_unique<WatchingStage>(p.string("name"), p.boolean("fail"));
  }
};

TEST(TestingKit, WritesArtifactsAtomicallyIntoTheGivenFolder) {
  kinelab::test::TempDir dir;
  const kt::PluginUnderTest plugin(std::make_shared<WatchingPlugin>());
  kt::TestContext ctx(dir.path());
  const auto r = plugin.run({}, {}, ctx);
  // While the writer ran: only a hidden temporary file beside the target, no target.
  EXPECT_FALSE(WatchingStage::target_existed);
  ASSERT_EQ(WatchingStage::seen.size(), 1u);
  EXPECT_EQ(WatchingStage::seen.begin()->rfind(".a.csv.tmp-", 0), 0u) << *WatchingStage::seen.begin();
  // Afterwards: the target with everything written, no temporary file, one record.
  ASSERT_EQ(r.artifacts.size(), 1u);
  EXPECT_EQ(r.artifacts[0].name, "out/a.csv");
  EXPECT_EQ(r.artifacts[0].description, "watched");
  EXPECT_EQ(r.artifacts[0].path, std::filesystem::canonical(dir.path()) / "out" / "a.csv");
  EXPECT_EQ(kinelab::test::read_file(r.artifacts[0].path), "first line\n");
  std::size_t files = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir.path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);

  // A writer that throws leaves neither the target nor its temporary file.
  kinelab::test::TempDir dir2;
  kt::TestContext ctx2(dir2.path());
  EXPECT_THROW(plugin.run({{"fail", true}}, {}, ctx2), kinelab::DataError);
  EXPECT_TRUE(ctx2.artifacts().empty());
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir2.path()))
    EXPECT_FALSE(e.is_regular_file()) << e.path();

  // Names leaving the folder, and the run's own input files, are refused as the host refuses them.
  kt::TestContext ctx3(dir.path());
  EXPECT_THROW(plugin.run({{"name", "../escape.csv"}}, {}, ctx3), kinelab::Error);
  EXPECT_THROW(plugin.run({{"name", "/tmp/abs.csv"}}, {}, ctx3), kinelab::Error);
  kinelab::test::write_file(dir / "in.csv", "input\n");
  try {
    plugin.run({{"name", "in.csv"}, {"input", (dir / "in.csv").string()}}, {}, ctx3);
    ADD_FAILURE() << "overwrote an input";
  } catch (const kinelab::Error& e) {
    EXPECT_NE(std::string(e.what()).find("it is an input of this run"), std::string::npos) << e.what();
  }
  EXPECT_EQ(kinelab::test::read_file(dir / "in.csv"), "input\n");
  // Without an output folder, writing is refused with a clear message.
  kt::TestContext no_dir;
  EXPECT_THROW(plugin.run({}, {}, no_dir), kinelab::Error);
}

TEST(TestingKit, WritesTheFixturesArtifactAndReadsItBack) {
  kinelab::test::TempDir dir;
  kt::TestContext ctx(dir.path());
  const auto r = kit().run({{"count", 2}, {"write", true}, {"label", "trial"}}, {}, ctx);
  ASSERT_EQ(r.artifacts.size(), 1u);
  EXPECT_EQ(r.artifacts[0].name, "trial/steps.txt");
  EXPECT_EQ(kinelab::test::read_file(dir / "trial" / "steps.txt"), "step 1\nstep 2\n");
}

}  // namespace
