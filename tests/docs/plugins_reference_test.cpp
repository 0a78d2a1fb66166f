// docs/plugins.md must be exactly what `kinelab describe --all --markdown` prints for the
// stock bundle, so the plugin reference cannot drift from the plugins' own declarations.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "support/test_support.hpp"

namespace {

using kinelab::test::read_file;
using kinelab::test::run_kinelab;
using kinelab::test::source_dir;

/// "line N: committed '...' / generated '...'" for the first line where `a` and `b` differ.
std::string first_difference(const std::string& committed, const std::string& generated) {
  std::istringstream a(committed), b(generated);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(a, la));
    const bool more_b = static_cast<bool>(std::getline(b, lb));
    if (!more_a && !more_b) return "the files differ only in their final line break";
    if (!more_a || !more_b || la != lb)
      return "first difference at line " + std::to_string(line) + ":\n  committed: " +
             (more_a ? la : std::string("<end of file>")) + "\n  generated: " +
             (more_b ? lb : std::string("<end of file>"));
  }
}

TEST(DocsPluginReference, CommittedFileIsWhatDescribeAllMarkdownPrints) {
  // Only the bundle: an empty KINELAB_PLUGIN_PATH adds no folder.
  const auto result = run_kinelab({"describe", "--all", "--markdown"}, {"KINELAB_PLUGIN_PATH="});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  ASSERT_NE(result.out.find("# Plugin reference"), std::string::npos) << result.out;
  const std::string committed = read_file(source_dir() / "docs" / "plugins.md");
  EXPECT_TRUE(committed == result.out) << "docs/plugins.md is stale: run scripts/update-docs\n"
                                       << first_difference(committed, result.out);
}

TEST(DocsPluginReference, EveryBundledPluginIsInTheReference) {
  // The reference lists every plugin that `kinelab plugins` finds, and no library of the
  // bundle was refused (a refused plugin would silently vanish from the docs).
  const auto plugins = run_kinelab({"plugins"}, {"KINELAB_PLUGIN_PATH="});
  ASSERT_EQ(plugins.exit_code, 0) << plugins.err;
  EXPECT_EQ(plugins.out.find("\nrefused:\n"), std::string::npos) << plugins.out;
  const std::string committed = read_file(source_dir() / "docs" / "plugins.md");
  std::istringstream lines(plugins.out);
  std::string line;
  int listed = 0;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == ' ' || line == "searched:" || line == "refused:") continue;
    if (line == "no plugins found") break;
    const std::string name = line.substr(0, line.find(' '));
    ++listed;
    EXPECT_NE(committed.find("### `" + name + "`"), std::string::npos)
        << name << " is missing from docs/plugins.md: run scripts/update-docs";
  }
  EXPECT_GT(listed, 0) << "no stock plugin found in the bundle:\n" << plugins.out;
}

}  // namespace
