// Plugin discovery through the CLI: `kinelab plugins` (text and --json) lists a fixture of
// every kind; KINELAB_PLUGIN_PATH, a config's plugin_paths (relative to the config file) and
// --plugin-path are searched; the current folder never is.
#include <gtest/gtest.h>

#include <optional>

#include "host_test_helpers.hpp"

namespace {

namespace fs = std::filesystem;
namespace th = kinelab::test::host;
using kinelab::test::TempDir;
using kinelab::test::write_file;

struct Fixture {
  std::string name, kind, library, summary;
};

const std::vector<Fixture> kEveryKind{
    {"fixture.points3d", "input", "points3d", "Synthetic 3D landmarks with a closed form (host test fixture)"},
    {"fixture.points2d", "input", "points2d", "Synthetic image points of one camera (host test fixture)"},
    {"fixture.calibration", "calibration", "calibration", "A fixed linear DLT per camera (host test fixture)"},
    {"fixture.sync", "synchronisation", "sync", "Shifts each camera's time base by a fixed offset (host test fixture)"},
    {"fixture.reconstruct", "reconstruction", "reconstruct", "Inverts fixture.calibration's linear DLT (host test fixture)"},
    {"fixture.passthrough", "conditioning", "passthrough",
     "Gives back the Points3D it received, unchanged and uncopied (host test fixture)"},
    {"fixture.metric", "metric", "metric", "One coordinate of one landmark as a series (host test fixture)"},
    {"fixture.events", "events", "events", "Upward threshold crossings of the first series (host test fixture)"},
    {"fixture.renderer", "renderer", "renderer", "Frame 0 as an SVG polyline (host test fixture)"},
    {"fixture.exporter", "exporter", "exporter", "Series, points or events as CSV (host test fixture)"},
};

/// Index of plugin `name` in a flattened `plugins --json`, or nullopt.
std::optional<int> plugin_index(const std::map<std::string, std::string>& flat, const std::string& name) {
  const int n = std::stoi(flat.at("plugins.#"));
  for (int i = 0; i < n; ++i)
    if (flat.at("plugins." + std::to_string(i) + ".name") == name) return i;
  return std::nullopt;
}

/// Index of a searched folder with `dir` in a flattened `plugins --json`, or nullopt.
std::optional<int> searched_index(const std::map<std::string, std::string>& flat, const fs::path& dir) {
  const int n = std::stoi(flat.at("searched.#"));
  for (int i = 0; i < n; ++i)
    if (flat.at("searched." + std::to_string(i) + ".dir") == dir.string()) return i;
  return std::nullopt;
}

TEST(HostDiscovery, PluginsListsAFixtureOfEveryKind) {
  const auto r = th::cli({"plugins", "--plugin-path", th::fixture_dir("good").string()}, th::plugin_env({}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = th::lines_of(r.out);
  for (const auto& f : kEveryKind) {
    const std::string head = f.name + " 1.0.0  [" + f.kind + "]  " + f.summary;
    auto it = std::find(lines.begin(), lines.end(), head);
    ASSERT_NE(it, lines.end()) << "no line '" << head << "' in\n" << r.out;
    ASSERT_NE(it + 1, lines.end());
    EXPECT_EQ(*(it + 1), "    " + th::fixture_library("good", f.library).string());
  }
  EXPECT_TRUE(th::has_line(r.out, "  " + th::fixture_dir("good").string() + "  [--plugin-path]")) << r.out;
}

TEST(HostDiscovery, PluginsJsonListsAFixtureOfEveryKind) {
  const auto r = th::cli({"plugins", "--json", "--plugin-path", th::fixture_dir("good").string()}, th::plugin_env({}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto flat = th::flatten_json_text(r.out);
  for (const auto& f : kEveryKind) {
    const auto i = plugin_index(flat, f.name);
    ASSERT_TRUE(i) << f.name << " missing in\n" << r.out;
    const std::string p = "plugins." + std::to_string(*i) + ".";
    EXPECT_EQ(flat.at(p + "kind"), f.kind);
    EXPECT_EQ(flat.at(p + "version"), "1.0.0");
    EXPECT_EQ(flat.at(p + "summary"), f.summary);
    EXPECT_EQ(flat.at(p + "library"), th::fixture_library("good", f.library).string());
    EXPECT_EQ(flat.at(p + "origin"), "--plugin-path");
  }
  // The declaration is there in full, e.g. fixture.points3d's `frames`.
  const std::string p = "plugins." + std::to_string(*plugin_index(flat, "fixture.points3d")) + ".params.0.";
  EXPECT_EQ(flat.at(p + "name"), "frames");
  EXPECT_EQ(flat.at(p + "type"), "integer");
  EXPECT_EQ(flat.at(p + "unit"), "frames");
  EXPECT_EQ(std::stod(flat.at(p + "min")), 1.0);
  EXPECT_EQ(std::stod(flat.at(p + "max")), 100000.0);
  EXPECT_EQ(flat.at(p + "default"), "5");
}

TEST(HostDiscovery, BundleNextToTheProgramIsSearched) {
  // An installed layout: <prefix>/bin/kinelab finds <prefix>/lib/kinelab/plugins.
  TempDir prefix;
  fs::create_directories(prefix / "bin");
  fs::create_directories(prefix / "lib/kinelab/plugins");
  fs::copy_file(th::isolated_cli(), prefix / "bin/kinelab");
  fs::copy_file(th::fixture_library("good", "metric"), prefix / "lib/kinelab/plugins/kinelab-host_fixture_metric.so");
  const auto r = kinelab::test::run({(prefix / "bin/kinelab").string(), "plugins", "--json"}, th::plugin_env({}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto flat = th::flatten_json_text(r.out);
  ASSERT_EQ(flat.at("plugins.#"), "1") << r.out;
  EXPECT_EQ(flat.at("plugins.0.name"), "fixture.metric");
  EXPECT_EQ(flat.at("plugins.0.origin"), "bundle");
  EXPECT_EQ(flat.at("searched.0.dir"), th::canonical_text(prefix / "lib/kinelab/plugins"));
  EXPECT_EQ(flat.at("searched.0.origin"), "bundle");
}

TEST(HostDiscovery, KinelabPluginPathIsSearchedInOrder) {
  // Two folders, colon-separated; an empty entry does not mean the current folder.
  const auto r = th::cli({"plugins", "--json"},
                             {"KINELAB_PLUGIN_PATH=" + th::fixture_dir("good").string() + "::" +
                              th::fixture_dir("missing_factory").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto flat = th::flatten_json_text(r.out);
  const auto i = plugin_index(flat, "fixture.points3d");
  ASSERT_TRUE(i) << r.out;
  EXPECT_EQ(flat.at("plugins." + std::to_string(*i) + ".origin"), "KINELAB_PLUGIN_PATH");
  const auto good = searched_index(flat, th::fixture_dir("good"));
  const auto other = searched_index(flat, th::fixture_dir("missing_factory"));
  ASSERT_TRUE(good && other) << r.out;
  EXPECT_LT(*good, *other);
  EXPECT_EQ(flat.at("searched." + std::to_string(*good) + ".origin"), "KINELAB_PLUGIN_PATH");
  EXPECT_EQ(std::stoi(flat.at("searched.#")), *other + 1) << "an empty entry was searched:\n" << r.out;
}

TEST(HostDiscovery, ConfigPluginPathsAreRelativeToTheConfigFile) {
  TempDir dir;
  fs::create_directories(dir / "project/plugins");
  for (const char* lib : {"points3d", "exporter"})
    fs::copy_file(th::fixture_library("good", lib), dir / "project/plugins" / th::fixture_library("good", lib).filename());
  write_file(dir / "project/configs/p.yaml",
             "kinelab: 1\nname: relative\nplugin_paths: [../plugins]\nstages:\n"
             "  - {id: src, use: fixture.points3d}\n"
             "  - {id: out, use: fixture.exporter, inputs: [src], with: {what: points}}\n");
  fs::create_directories(dir / "elsewhere");  // the cwd: ../plugins from here does not exist
  const auto listed = th::kinelab_in(dir / "elsewhere", {"plugins", "--json", "--config", "../project/configs/p.yaml"},
                                     th::plugin_env({}));
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  const auto flat = th::flatten_json_text(listed.out);
  const auto i = plugin_index(flat, "fixture.points3d");
  ASSERT_TRUE(i) << listed.out;
  const std::string p = "plugins." + std::to_string(*i) + ".";
  EXPECT_EQ(flat.at(p + "library"), th::canonical_text(dir / "project/plugins/kinelab-host_fixture_points3d.so"));
  EXPECT_EQ(flat.at(p + "origin"), "config plugin_paths");
  EXPECT_FALSE(plugin_index(flat, "fixture.metric")) << "only the copied plugins are in that folder";

  const auto ran = th::kinelab_in(dir / "elsewhere", {"run", "../project/configs/p.yaml", "--out", "o"}, th::plugin_env({}));
  EXPECT_EQ(ran.exit_code, 0) << ran.err;
  EXPECT_TRUE(fs::exists(dir / "elsewhere/o/export.csv"));
}

TEST(HostDiscovery, PluginPathOptionIsRelativeToTheCurrentFolder) {
  const auto r = th::kinelab_in(th::fixture_dir("good").parent_path(), {"plugins", "--json", "--plugin-path", "good"},
                                th::plugin_env({}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto flat = th::flatten_json_text(r.out);
  const auto i = plugin_index(flat, "fixture.metric");
  ASSERT_TRUE(i) << r.out;
  EXPECT_EQ(flat.at("plugins." + std::to_string(*i) + ".origin"), "--plugin-path");
  EXPECT_EQ(flat.at("plugins." + std::to_string(*i) + ".library"), th::fixture_library("good", "metric").string());
}

TEST(HostDiscovery, NothingIsLoadedFromTheCurrentFolder) {
  TempDir cwd;
  fs::copy_file(th::fixture_library("good", "points3d"), cwd / "kinelab-host_fixture_points3d.so");
  write_file(cwd / "p.yaml", "kinelab: 1\nname: cwd\nstages:\n  - {id: src, use: fixture.points3d}\n");
  // KINELAB_PLUGIN_PATH with only empty entries, no --plugin-path, no plugin_paths.
  const auto listed = th::kinelab_in(cwd.path(), {"plugins", "--json"}, {"KINELAB_PLUGIN_PATH=::"});
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  const auto flat = th::flatten_json_text(listed.out);
  EXPECT_FALSE(plugin_index(flat, "fixture.points3d")) << listed.out;
  EXPECT_FALSE(searched_index(flat, cwd.path())) << listed.out;
  EXPECT_EQ(listed.out.find(cwd.path().string()), std::string::npos) << listed.out;

  const auto validated = th::kinelab_in(cwd.path(), {"validate", "p.yaml"}, {"KINELAB_PLUGIN_PATH=::"});
  EXPECT_EQ(validated.exit_code, 2);
  EXPECT_NE(validated.err.find("error: unknown plugin 'fixture.points3d'"), std::string::npos) << validated.err;
}

TEST(HostDiscovery, SameFolderFromEnvironmentAndOptionIsNoDuplicate) {
  const auto r = th::cli({"plugins", "--json", "--plugin-path", th::fixture_dir("good").string()},
                             th::plugin_env({th::fixture_dir("good")}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto flat = th::flatten_json_text(r.out);
  ASSERT_TRUE(plugin_index(flat, "fixture.points3d")) << r.out;
  EXPECT_EQ(r.out.find("duplicate"), std::string::npos) << r.out;
}

TEST(HostDiscovery, MissingFoldersAreReported) {
  TempDir dir;
  const auto r = th::cli({"plugins", "--plugin-path", (dir / "absent").string()},
                             th::plugin_env({dir / "absent-env"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(th::has_line(r.out, "  " + (dir / "absent").string() + ": refused: plugin folder from --plugin-path does not exist"))
      << r.out;
  EXPECT_TRUE(th::has_line(r.out, "  " + (dir / "absent-env").string() +
                                      ": refused: plugin folder from KINELAB_PLUGIN_PATH does not exist"))
      << r.out;
  // A config's missing plugin folder is a config error at its line.
  write_file(dir / "p.yaml", "kinelab: 1\nname: x\nplugin_paths: [nowhere]\nstages:\n  - {id: src, use: fixture.points3d}\n");
  const auto v = th::cli({"validate", (dir / "p.yaml").string()}, th::plugin_env({th::fixture_dir("good")}));
  EXPECT_EQ(v.exit_code, 2) << v.err;
  EXPECT_TRUE(th::has_line(v.err, (dir / "p.yaml").string() + ":3:16: error: plugin folder " + (dir / "nowhere").string() +
                                      " does not exist (plugin_paths are relative to the config file)"))
      << v.err;
}

TEST(HostDescribe, DescribeShowsTheDeclaration) {
  const auto r = th::cli({"describe", "fixture.points3d"}, th::plugin_env({th::fixture_dir("good")}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(th::has_line(r.out, "fixture.points3d 1.0.0 (input)")) << r.out;
  EXPECT_TRUE(th::has_line(r.out, "  frames : integer, frames, in [1, 100000], default 5")) << r.out;
  EXPECT_TRUE(th::has_line(r.out, "  points : Points3D (one) - synthetic landmarks")) << r.out;
  const auto typo = th::cli({"describe", "fixture.pionts3d"}, th::plugin_env({th::fixture_dir("good")}));
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_TRUE(th::has_line(typo.err, "kinelab: error: unknown plugin 'fixture.pionts3d' (did you mean "
                                     "'fixture.points3d'?); 'kinelab plugins' lists the available plugins"))
      << typo.err;
}

}  // namespace
