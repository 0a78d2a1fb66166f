// Plugin manifests (kinelab-foo.manifest.json beside kinelab-foo.so, written by
// kinelab-manifest through kinelab_add_plugin): a library whose manifest is missing,
// unreadable or stale is loaded instead and `kinelab plugins` says so on one line; a
// manifest that lies about the declaration is caught when the library is loaded, and the
// library's own declaration is used; a manifest whose library fails the ABI check when
// loaded gives that refusal, with the library's path, at the config's use: line.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include <kinelab/abi.hpp>

#include "host_test_helpers.hpp"

namespace {

namespace fs = std::filesystem;
namespace th = kinelab::test::host;
using kinelab::test::read_file;
using kinelab::test::TempDir;
using kinelab::test::write_file;

const std::string kFix = "(rebuild the plugin: kinelab_add_plugin() writes its manifest)";

fs::path manifest_of(const fs::path& library) {
  return library.parent_path() / (library.stem().string() + ".manifest.json");
}

// Copies fixture library `name` of group `group` (and its manifest when `with_manifest`)
// into `dir` as `file_name`; returns the copied library.
fs::path copy_fixture(const fs::path& dir, const std::string& group, const std::string& name, bool with_manifest,
                      const std::string& file_name = "") {
  const auto lib = th::fixture_library(group, name);
  const fs::path to = dir / (file_name.empty() ? lib.filename().string() : file_name);
  fs::copy_file(lib, to);
  if (with_manifest) fs::copy_file(manifest_of(lib), manifest_of(to));
  return to;
}

// Replaces the first match of `pattern` in `file`; fails the test when there is none.
void edit(const fs::path& file, const std::string& pattern, const std::string& replacement) {
  const std::string text = read_file(file);
  const std::regex re(pattern);
  ASSERT_TRUE(std::regex_search(text, re)) << pattern << " not in " << file;
  write_file(file, std::regex_replace(text, re, replacement, std::regex_constants::format_first_only));
}

// Sets the manifest's library size and hash to those of `library` (a manifest that
// describes these bytes, whatever else it says).
void tie_to(const fs::path& manifest, const fs::path& library) {
  edit(manifest, R"("size": [0-9]+)", "\"size\": " + std::to_string(fs::file_size(library)));
  edit(manifest, R"("sha256": "[0-9a-f]+")", "\"sha256\": \"" + th::sha256sum(library) + "\"");
}

// The line after `file`'s line in `kinelab plugins` output ("" when none).
std::string line_after_library(const std::string& out, const fs::path& file) {
  const auto lines = th::lines_of(out);
  for (std::size_t i = 0; i + 1 < lines.size(); ++i)
    if (lines[i] == "    " + th::canonical_text(file)) return lines[i + 1];
  return "";
}

kinelab::test::CommandResult plugins_in(const fs::path& dir, const std::vector<std::string>& env = {}) {
  auto e = th::plugin_env({});
  e.insert(e.end(), env.begin(), env.end());
  return th::cli({"plugins", "--plugin-path", dir.string()}, e);
}

// A config of fixture.points3d -> fixture.metric, the metric from folder `plugins` (where
// points3d is copied too, with its manifest).
fs::path metric_config(const TempDir& dir, const fs::path& plugins, const std::string& metric_with) {
  copy_fixture(plugins, "good", "points3d", true);
  write_file(dir / "p.yaml", "kinelab: 1\nname: m\nplugin_paths: [" + plugins.string() +
                                 "]\nstages:\n  - {id: src, use: fixture.points3d}\n"
                                 "  - {id: hipx, use: fixture.metric, inputs: [src]" + metric_with + "}\n");
  return dir / "p.yaml";
}

TEST(HostManifest, EveryBuiltPluginHasAFreshManifest) {
  for (const std::string name : {"metric", "vtk_points", "qt_text"}) {
    const auto lib = th::fixture_library("good", name);
    const std::string text = read_file(manifest_of(lib));
    EXPECT_NE(text.find("\"sha256\": \"" + th::sha256sum(lib) + "\""), std::string::npos) << name;
    EXPECT_NE(text.find("\"size\": " + std::to_string(fs::file_size(lib)) + ","), std::string::npos) << name;
    EXPECT_NE(text.find("\"name\": \"fixture." + name + "\""), std::string::npos) << name;
  }
  const auto r = th::cli({"plugins", "--plugin-path", th::fixture_dir("good").string()}, th::plugin_env({}));
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.find("manifest:"), std::string::npos) << r.out;
  const auto flat = th::flatten_json_text(
      th::cli({"plugins", "--json", "--plugin-path", th::fixture_dir("good").string()}, th::plugin_env({})).out);
  for (int i = 0; i < std::stoi(flat.at("plugins.#")); ++i) {
    const std::string p = "plugins." + std::to_string(i) + ".";
    EXPECT_EQ(flat.at(p + "manifest"), "ok") << flat.at(p + "name");
    EXPECT_EQ(flat.at(p + "loaded"), "false") << flat.at(p + "name");
  }
}

TEST(HostManifest, AMissingManifestLoadsTheLibraryAndSaysSo) {
  TempDir dir;
  const auto lib = copy_fixture(dir.path(), "good", "metric", false);
  const auto r = plugins_in(dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(th::has_line(r.out, "fixture.metric 1.0.0  [metric]  One coordinate of one landmark as a series (host test fixture)"))
      << r.out;
  EXPECT_EQ(line_after_library(r.out, lib),
            "    manifest: no manifest kinelab-host_fixture_metric.manifest.json; the library was loaded to read its "
            "declaration " + kFix)
      << r.out;
  // --json says the same, and that the library is loaded.
  const auto flat = th::flatten_json_text(
      th::cli({"plugins", "--json", "--plugin-path", dir.path().string()}, th::plugin_env({})).out);
  ASSERT_EQ(flat.at("plugins.#"), "1");
  EXPECT_EQ(flat.at("plugins.0.loaded"), "true");
  EXPECT_EQ(flat.at("plugins.0.manifest"), "no manifest kinelab-host_fixture_metric.manifest.json; the library was "
                                           "loaded to read its declaration " + kFix);
  TempDir cfg;
  const auto v = th::cli({"validate", metric_config(cfg, dir.path(), ", with: {landmark: hip}").string()}, th::plugin_env({}));
  EXPECT_EQ(v.exit_code, 0) << v.err;
}

TEST(HostManifest, AStaleManifestLoadsTheLibraryAndSaysWhy) {
  TempDir dir;
  const auto lib = copy_fixture(dir.path(), "good", "metric", true);
  edit(manifest_of(lib), R"("sha256": "[0-9a-f]+")", "\"sha256\": \"" + std::string(64, '0') + "\"");
  auto r = plugins_in(dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(line_after_library(r.out, lib),
            "    manifest: manifest kinelab-host_fixture_metric.manifest.json is stale: the library's SHA-256 differs; the "
            "library was loaded to read its declaration " + kFix)
      << r.out;
  tie_to(manifest_of(lib), lib);
  edit(manifest_of(lib), R"("size": [0-9]+)", "\"size\": 12");
  r = plugins_in(dir.path());
  EXPECT_EQ(line_after_library(r.out, lib),
            "    manifest: manifest kinelab-host_fixture_metric.manifest.json is stale: the library's size differs; the "
            "library was loaded to read its declaration " + kFix)
      << r.out;
  // The library itself changed (a rebuild without its manifest): stale too.
  tie_to(manifest_of(lib), lib);
  {
    std::ofstream append(lib, std::ios::binary | std::ios::app);
    append << "x";
  }
  r = plugins_in(dir.path());
  EXPECT_NE(line_after_library(r.out, lib).find("is stale: the library's size differs"), std::string::npos) << r.out;
}

TEST(HostManifest, AnUnreadableManifestLoadsTheLibraryAndSaysWhy) {
  TempDir dir;
  const auto lib = copy_fixture(dir.path(), "good", "metric", true);
  write_file(manifest_of(lib), "{\"kinelab_manifest\": 99}\n");
  auto r = plugins_in(dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(line_after_library(r.out, lib),
            "    manifest: manifest kinelab-host_fixture_metric.manifest.json is unreadable: manifest format 99, this host "
            "reads format 1; the library was loaded to read its declaration " + kFix)
      << r.out;
  write_file(manifest_of(lib), "{\"kinelab_manifest\": 1, \"library\": [\n");
  r = plugins_in(dir.path());
  EXPECT_NE(line_after_library(r.out, lib).find("is unreadable: not JSON"), std::string::npos) << r.out;
  // Manifests are read as JSON, strictly (not as the YAML that JSON also is): YAML that is
  // not JSON is unreadable too, at the byte where JSON stops.
  write_file(manifest_of(lib), "kinelab_manifest: 1\n");
  r = plugins_in(dir.path());
  EXPECT_NE(line_after_library(r.out, lib).find("is unreadable: not JSON: byte 1: unexpected character 'k'"),
            std::string::npos)
      << r.out;
  EXPECT_TRUE(th::has_line(r.out, "fixture.metric 1.0.0  [metric]  One coordinate of one landmark as a series (host test fixture)"));
}

TEST(HostManifest, AManifestThatLiesAboutTheDeclarationIsCaughtWhenTheLibraryLoads) {
  TempDir dir;
  const auto lib = copy_fixture(dir.path(), "good", "metric", true);
  // The manifest says 'landmark' is optional with a default and gives another summary;
  // its size and hash still match, so only loading the library can tell.
  edit(manifest_of(lib), R"("summary": "[^"]*")", R"("summary": "A lie")");
  edit(manifest_of(lib), R"("name": "landmark", "type": "string", "unit": "", "required": true, "has_default": false, "default": null)",
       R"("name": "landmark", "type": "string", "unit": "", "required": false, "has_default": true, "default": "hip")");
  // Listing reads the manifest only; KINELAB_LOAD_ALL=1 loads and compares.
  EXPECT_TRUE(th::has_line(plugins_in(dir.path()).out, "fixture.metric 1.0.0  [metric]  A lie"));
  const auto all = plugins_in(dir.path(), {"KINELAB_LOAD_ALL=1"});
  EXPECT_TRUE(th::has_line(all.out, "fixture.metric 1.0.0  [metric]  One coordinate of one landmark as a series (host test fixture)"))
      << all.out;
  EXPECT_EQ(line_after_library(all.out, lib),
            "    manifest: manifest declares summary differently from the library; the library's declaration is used " + kFix)
      << all.out;
  // validate loads the library: the real declaration (landmark required) decides.
  TempDir cfg;
  const auto v = th::cli({"validate", metric_config(cfg, dir.path(), "").string()}, th::plugin_env({}));
  EXPECT_EQ(v.exit_code, 2) << v.err;
  const auto errors = th::error_lines(v.err);
  ASSERT_EQ(errors.size(), 1u) << v.err;
  EXPECT_NE(errors[0].find("is missing required parameter 'landmark'"), std::string::npos) << errors[0];
  EXPECT_TRUE(th::has_line(v.err, "warning: " + th::canonical_text(lib) +
                                      ": manifest declares summary differently from the library; the library's "
                                      "declaration is used " + kFix))
      << v.err;
}

TEST(HostManifest, AManifestThatNamesAnotherPluginIsRefusedWhenTheLibraryLoads) {
  TempDir dir;
  const auto lib = copy_fixture(dir.path(), "good", "metric", true);
  edit(manifest_of(lib), R"("name": "fixture.metric")", R"("name": "fixture.other")");
  TempDir cfg;
  write_file(cfg / "p.yaml", "kinelab: 1\nname: x\nstages:\n  - id: m\n    use: fixture.other\n");
  const auto v = th::cli({"validate", (cfg / "p.yaml").string(), "--plugin-path", dir.path().string()}, th::plugin_env({}));
  EXPECT_EQ(v.exit_code, 2) << v.err;
  EXPECT_EQ(th::error_lines(v.err),
            std::vector<std::string>{th::canonical_text(cfg / "p.yaml") +
                                     ":5:10: error: plugin 'fixture.other' cannot be used: its library " +
                                     th::canonical_text(lib) +
                                     " was refused: its manifest declares plugin 'fixture.other' but the library holds "
                                     "'fixture.metric' " + kFix})
      << v.err;
}

TEST(HostManifest, AManifestWhoseLibraryFailsTheAbiCheckGivesTheRefusalAtTheUseLine) {
  TempDir dir;
  // A good plugin's manifest, tied to the wrong-ABI fixture's bytes: it claims a good record.
  const auto lib = copy_fixture(dir.path(), "wrong_abi", "wrong_abi", false, "kinelab-lying_abi.so");
  fs::copy_file(manifest_of(th::fixture_library("good", "metric")), manifest_of(lib));
  tie_to(manifest_of(lib), lib);
  edit(manifest_of(lib), R"("name": "fixture.metric")", R"("name": "fixture.lying_abi")");
  // Listing does not load it (its factory would abort the process).
  const auto r = plugins_in(dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("fixture.lying_abi 1.0.0  [metric]"), std::string::npos) << r.out;
  const auto host = kinelab::current_abi_record();
  const std::string reason = "built for kinelab SDK " + std::to_string(host.sdk_major + 1) + ".x, this host is SDK " +
                             std::to_string(host.sdk_major) + ".x; rebuild the plugin against this SDK";
  TempDir cfg;
  write_file(cfg / "p.yaml", "kinelab: 1\nname: x\nstages:\n  - id: m\n    use: fixture.lying_abi\n");
  for (const std::string cmd : {"validate", "run"}) {
    std::vector<std::string> args{cmd, (cfg / "p.yaml").string(), "--plugin-path", dir.path().string()};
    if (cmd == "run") args.insert(args.end(), {"--out", (cfg / "out").string()});
    const auto v = th::cli(args, th::plugin_env({}));
    EXPECT_EQ(v.exit_code, 2) << v.err;
    EXPECT_EQ(th::error_lines(v.err),
              std::vector<std::string>{th::canonical_text(cfg / "p.yaml") +
                                       ":5:10: error: plugin 'fixture.lying_abi' cannot be used: its library " +
                                       th::canonical_text(lib) + " was refused: " + reason})
        << v.err;
  }
  EXPECT_FALSE(fs::exists(cfg / "out"));
}

TEST(HostManifest, ARefusedLibraryIsNamedAtTheUseLineByItsFileName) {
  TempDir dir;
  // kinelab-fixture_wrong_abi.so provides (by its name) fixture.wrong_abi; its manifest
  // has no declaration, so the host refuses it at scan time.
  const auto lib = copy_fixture(dir.path(), "wrong_abi", "wrong_abi", false, "kinelab-fixture_wrong_abi.so");
  TempDir cfg;
  write_file(cfg / "p.yaml", "kinelab: 1\nname: x\nstages:\n  - id: m\n    use: fixture.wrong_abi\n"
                             "  - id: n\n    use: fixture.nowhere\n");
  const auto v = th::cli({"validate", (cfg / "p.yaml").string(), "--plugin-path", dir.path().string()}, th::plugin_env({}));
  EXPECT_EQ(v.exit_code, 2) << v.err;
  const auto errors = th::error_lines(v.err);
  ASSERT_EQ(errors.size(), 2u) << v.err;
  const auto host = kinelab::current_abi_record();
  EXPECT_EQ(errors[0], th::canonical_text(cfg / "p.yaml") + ":5:10: error: plugin 'fixture.wrong_abi' cannot be used: its library " +
                           th::canonical_text(lib) + " was refused: built for kinelab SDK " +
                           std::to_string(host.sdk_major + 1) + ".x, this host is SDK " + std::to_string(host.sdk_major) +
                           ".x; rebuild the plugin against this SDK");
  // A name no library matches is still unknown.
  EXPECT_NE(errors[1].find(":7:10: error: unknown plugin 'fixture.nowhere'"), std::string::npos) << errors[1];
}

}  // namespace
