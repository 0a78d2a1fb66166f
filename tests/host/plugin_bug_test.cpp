// A plugin's own bug (reading a declared string parameter as a number) is reported as the
// plugin's, naming the plugin and its library, not as an error in the user's config.
#include <gtest/gtest.h>

#include "host_test_helpers.hpp"

namespace {

namespace th = kinelab::test::host;
using kinelab::test::TempDir;
using kinelab::test::write_file;

const std::string kBug =
    "read parameter 'label' (declared string) as a number: a bug in the plugin, report it to its author";

TEST(HostPluginBug, WrongAccessorInCreateBlamesThePlugin) {
  TempDir dir;
  write_file(dir / "p.yaml",
             "kinelab: 1\nname: bug\nstages:\n"
             "  - id: b\n"
             "    use: fixture.buggy\n"
             "    with: {label: hip}\n");
  const auto r = th::cli({"validate", (dir / "p.yaml").string()}, th::plugin_env({th::fixture_dir("good")}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(th::error_lines(r.err), std::vector<std::string>{th::fixture_library("good", "buggy").string() +
                                                             ": error: plugin fixture.buggy (stage 'b') " + kBug})
      << r.err;
  // Not at the user's line: nothing names p.yaml.
  EXPECT_EQ(r.err.find("p.yaml"), std::string::npos) << r.err;
}

TEST(HostPluginBug, WrongAccessorInRunBlamesThePlugin) {
  TempDir dir;
  write_file(dir / "p.yaml",
             "kinelab: 1\nname: bug\nstages:\n"
             "  - {id: b, use: fixture.buggy, with: {read_in: run}}\n");
  const auto r = th::cli({"run", (dir / "p.yaml").string(), "--out", (dir / "out").string()},
                         th::plugin_env({th::fixture_dir("good")}));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("stage 'b' (fixture.buggy)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(kBug), std::string::npos) << r.err;
}

}  // namespace
