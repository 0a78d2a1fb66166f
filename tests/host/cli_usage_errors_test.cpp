// --set errors and command-line usage errors: exit status 2 with a message naming what was
// wrong; --set problems name the --set option instead of a line.
#include <gtest/gtest.h>

#include <kinelab/sdk_version.hpp>

#include "config_error_check.hpp"
#include "host_test_helpers.hpp"

namespace {

namespace th = kinelab::test::host;
using th::expect_config_errors;

const std::string kPicky =
    "kinelab: 1\n"
    "name: picky\n"
    "stages:\n"
    "  - id: p\n"
    "    use: fixture.picky\n"
    "    with: {low: 0, high: 2}\n";

TEST(HostCliSet, UnknownStage) {
  expect_config_errors({.config = kPicky,
                        .errors = {"--set q.high: error: no stage 'q' in {file} (did you mean 'p'?)"},
                        .extra_args = {"--set", "q.high=3"}});
}

TEST(HostCliSet, Malformed) {
  for (const std::string bad : {"high=3", "p.high", ".high=3", "p.=3"})
    expect_config_errors({.config = kPicky,
                          .errors = {"--set " + bad + ": error: expected STAGE.PARAM=VALUE, e.g. --set filter.cutoff_hz=8"},
                          .extra_args = {"--set", bad}});
}

TEST(HostCliSet, UnknownParameter) {
  expect_config_errors({.config = kPicky,
                        .errors = {"--set p.hihg: error: unknown parameter 'hihg' for plugin fixture.picky (did you mean "
                                   "'high'?); it takes: low, high"},
                        .extra_args = {"--set", "p.hihg=3"}});
}

TEST(HostCliSet, WrongType) {
  expect_config_errors({.config = kPicky,
                        .errors = {"--set p.high: error: parameter 'high' of fixture.picky: expected a number, got string abc"},
                        .extra_args = {"--set", "p.high=abc"}});
}

TEST(HostCliSet, UnparsableValue) {
  expect_config_errors({.config = kPicky,
                        .errors = {"--set p.high: error: cannot parse value '[1': end of sequence flow not found"},
                        .extra_args = {"--set", "p.high=[1"}});
}

TEST(HostCliSet, ParamErrorFromCreateNamesTheOption) {
  expect_config_errors({.config = kPicky,
                        .errors = {"--set p.high: error: parameter 'high' of stage 'p' (fixture.picky): high (-1 m) must "
                                   "be greater than low (0 m)"},
                        .extra_args = {"--set", "p.high=-1"}});
}

TEST(HostCliSet, SetProblemsComeBeforeFileProblems) {
  expect_config_errors({.config = "kinelab: 1\n"
                                  "name: picky\n"
                                  "stages:\n"
                                  "  - id: p\n"
                                  "    use: fixture.picky\n"
                                  "    with: {low: 0, hihg: 2}\n",
                        .errors = {"--set p.high: error: parameter 'high' of fixture.picky: expected a number, got string x",
                                   "{file}:6:20: error: unknown parameter 'hihg' for plugin fixture.picky (did you mean "
                                   "'high'?); it takes: low, high"},
                        .extra_args = {"--set", "p.high=x"}});
}

struct Usage {
  std::vector<std::string> args;
  std::string error;  ///< the expected stderr line
};

TEST(HostCliUsage, UnknownOptionsAndCommandsExitWith2) {
  const std::vector<Usage> cases{
      {{"rnu", "p.yaml"}, "kinelab: error: unknown command 'rnu' (did you mean 'run'?); see 'kinelab --help'"},
      {{"frobnicate"}, "kinelab: error: unknown command 'frobnicate'; see 'kinelab --help'"},
      {{"run", "p.yaml", "--ot", "x"}, "kinelab: error: unknown option '--ot' (did you mean '--out'?)"},
      {{"validate", "p.yaml", "--sett", "a.b=1"}, "kinelab: error: unknown option '--sett' (did you mean '--set'?)"},
      {{"plugins", "-x"}, "kinelab: error: unknown option '-x'"},
      {{"run", "p.yaml", "--out"}, "kinelab: error: --out needs a value"},
      {{"run", "p.yaml", "--threads", "0"}, "kinelab: error: --threads needs a whole number from 1 to 1024, got '0'"},
      {{"run"}, "kinelab: error: 'run' needs a CONFIG file"},
      {{"validate", "a.yaml", "b.yaml"}, "kinelab: error: 'validate' takes one CONFIG, got 'b.yaml' too"},
      {{"plugins", "extra"}, "kinelab: error: 'plugins' takes no arguments (use --config CONFIG for a config's plugin_paths)"},
      {{"describe"}, "kinelab: error: 'describe' needs one PLUGIN name (or --all)"},
      {{"frobnicate", "--help"}, "kinelab: error: unknown command 'frobnicate'"},
  };
  for (const auto& c : cases) {
    const auto r = th::cli(c.args, th::plugin_env({}));
    std::string joined;
    for (const auto& a : c.args) joined += " " + a;
    EXPECT_EQ(r.exit_code, 2) << "kinelab" << joined;
    EXPECT_EQ(r.err, c.error + "\n") << "kinelab" << joined;
  }
}

TEST(HostCliUsage, OptionsACommandDoesNotTakeAreRefused) {
  const std::vector<Usage> cases{
      {{"validate", "p.yaml", "--out", "x"},
       "kinelab: error: 'validate' does not take option '--out'; see 'kinelab validate --help'"},
      {{"validate", "p.yaml", "--threads", "2"},
       "kinelab: error: 'validate' does not take option '--threads'; see 'kinelab validate --help'"},
      {{"run", "p.yaml", "--json"}, "kinelab: error: 'run' does not take option '--json'; see 'kinelab run --help'"},
      {{"plugins", "--all"}, "kinelab: error: 'plugins' does not take option '--all'; see 'kinelab plugins --help'"},
      {{"plugins", "--set", "a.b=1"},
       "kinelab: error: 'plugins' does not take option '--set'; see 'kinelab plugins --help'"},
      {{"describe", "x", "--config", "p.yaml"},
       "kinelab: error: 'describe' does not take option '--config'; see 'kinelab describe --help'"},
      {{"describe", "--all", "--quiet"},
       "kinelab: error: 'describe' does not take option '--quiet'; see 'kinelab describe --help'"},
  };
  for (const auto& c : cases) {
    const auto r = th::cli(c.args, th::plugin_env({}));
    std::string joined;
    for (const auto& a : c.args) joined += " " + a;
    EXPECT_EQ(r.exit_code, 2) << "kinelab" << joined;
    EXPECT_EQ(r.err, c.error + "\n") << "kinelab" << joined;
  }
}

TEST(HostCliUsage, NoCommandPrintsHelpAndExitsWith2) {
  const auto r = th::cli({}, th::plugin_env({}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.out.find("Usage:"), std::string::npos);
}

TEST(HostCliUsage, HelpAndVersionExitWith0) {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"--help"}, {"run", "--help"}, {"validate", "--help"}, {"plugins", "--help"}, {"describe", "--help"}}) {
    const auto r = th::cli(args, th::plugin_env({}));
    EXPECT_EQ(r.exit_code, 0) << args[0];
    EXPECT_NE(r.out.find("Usage:"), std::string::npos) << args[0];
  }
  const auto v = th::cli({"--version"}, th::plugin_env({}));
  EXPECT_EQ(v.exit_code, 0);
  // Host and SDK versions are both the project version.
  EXPECT_EQ(v.out.rfind("kinelab " KINELAB_SDK_VERSION_STRING " (SDK " KINELAB_SDK_VERSION_STRING ", ", 0), 0u) << v.out;
}

}  // namespace
