// Broken plugin libraries: each is refused with one line naming the file and the reason,
// in `kinelab plugins` (text and --json) and as a warning of validate/run, and never
// called into (the wrong-ABI fixtures' factories abort the process).
#include <gtest/gtest.h>

#include <kinelab/abi.hpp>
#include <kinelab/plugin.hpp>

#include "host_test_helpers.hpp"

namespace {

namespace fs = std::filesystem;
namespace th = kinelab::test::host;
using kinelab::test::TempDir;
using kinelab::test::write_file;

struct Broken {
  std::string group;    ///< fixture folder
  std::string library;  ///< fixture library name
  std::string reason;   ///< the expected one-line reason
};

std::vector<Broken> broken_fixtures() {
  const auto host = kinelab::current_abi_record();
  const std::uint32_t other_align = host.eigen_max_align_bytes == 16 ? 32 : 16;  // as the fixture writes it
  return {
      {"wrong_abi", "wrong_abi",
       "built for kinelab SDK " + std::to_string(host.sdk_major + 1) + ".x, this host is SDK " +
           std::to_string(host.sdk_major) + ".x; rebuild the plugin against this SDK"},
      // While the major is 0 every minor is breaking: minor - 1 and minor + 1 are refused alike.
      {"older_minor", "older_minor",
       "built for kinelab SDK " + std::to_string(host.sdk_major) + "." + std::to_string(host.sdk_minor - 1) +
           ", this host is SDK " + std::to_string(host.sdk_major) + "." + std::to_string(host.sdk_minor) +
           "; rebuild the plugin against this SDK"},
      {"newer_minor", "newer_minor",
       "built for kinelab SDK " + std::to_string(host.sdk_major) + "." + std::to_string(host.sdk_minor + 1) +
           ", this host is SDK " + std::to_string(host.sdk_major) + "." + std::to_string(host.sdk_minor) +
           "; rebuild the plugin against this SDK"},
      {"eigen_align", "eigen_align",
       "Eigen alignment " + std::to_string(other_align) + " bytes, this host uses " +
           std::to_string(host.eigen_max_align_bytes) +
           " (different SIMD flags: build plugin and host with the same -march)"},
      {"missing_factory", "missing_factory",
       "no kinelab_create_plugin factory (use KINELAB_PLUGIN(YourPlugin) in one source file)"},
      {"throwing_ctor", "throwing_ctor", "its plugin constructor threw: fixture constructor refuses to start: no licence file"},
      {"no_record", "no_record", "no kinelab_abi record (not built with KINELAB_PLUGIN from the kinelab SDK)"},
      {"invalid_decl", "invalid_decl", "invalid plugin declaration: default of 'count': expected an integer, got string three"},
      {"wrong_struct_size", "wrong_struct_size",
       "invalid plugin declaration: its PluginInfo is 16 bytes, this host's " + std::to_string(sizeof(kinelab::PluginInfo)) +
           " (rebuild it against this SDK; keep struct_size's default)"},
      {"duplicate", "duplicate_second",
       "duplicate plugin name 'fixture.duplicate': also provided by " +
           th::fixture_library("duplicate", "duplicate_first").string() + "; both are refused, remove one"},
  };
}

// gtest prints parameters in test names and messages: the folder is enough.
void PrintTo(const Broken& b, std::ostream* os) { *os << b.group; }

Broken find_broken(const std::string& group) {
  for (const auto& b : broken_fixtures())
    if (b.group == group) return b;
  throw std::runtime_error("no broken fixture " + group);
}

std::string refusal_line(const Broken& b) {
  return th::fixture_library(b.group, b.library).string() + ": refused: " + b.reason;
}

class HostBrokenPlugin : public ::testing::TestWithParam<Broken> {};

TEST_P(HostBrokenPlugin, PluginsNamesTheFileAndTheReason) {
  const Broken& b = GetParam();
  const auto r = th::cli({"plugins", "--plugin-path", th::fixture_dir(b.group).string()}, th::plugin_env({}));
  ASSERT_EQ(r.exit_code, 0) << r.err;  // listing is not an error; the library is just not used
  EXPECT_TRUE(th::has_line(r.out, "  " + refusal_line(b))) << r.out;
  EXPECT_EQ(b.reason.find('\n'), std::string::npos);
  for (const auto& line : th::lines_of(r.out)) EXPECT_NE(line.rfind("fixture.", 0), 0u) << "listed: " << line;
}

TEST_P(HostBrokenPlugin, PluginsJsonNamesTheFileAndTheReason) {
  const Broken& b = GetParam();
  const auto r = th::cli({"plugins", "--json", "--plugin-path", th::fixture_dir(b.group).string()}, th::plugin_env({}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto flat = th::flatten_json_text(r.out);
  bool found = false;
  for (int i = 0; i < std::stoi(flat.at("refused.#")); ++i) {
    const std::string p = "refused." + std::to_string(i) + ".";
    if (flat.at(p + "file") == th::fixture_library(b.group, b.library).string()) {
      EXPECT_EQ(flat.at(p + "reason"), b.reason);
      found = true;
    }
  }
  EXPECT_TRUE(found) << r.out;
  for (int i = 0; i < std::stoi(flat.at("plugins.#")); ++i)
    EXPECT_NE(flat.at("plugins." + std::to_string(i) + ".name").rfind("fixture.", 0), 0u);
}

TEST_P(HostBrokenPlugin, ValidateAndRunWarnAndStillRunTheGoodPlugins) {
  const Broken& b = GetParam();
  TempDir dir;
  write_file(dir / "p.yaml", "kinelab: 1\nname: warned\nplugin_paths: [" + th::fixture_dir("good").string() + ", " +
                                 th::fixture_dir(b.group).string() + "]\nstages:\n  - {id: src, use: fixture.points3d}\n");
  for (const std::string cmd : {"validate", "run"}) {
    std::vector<std::string> args{cmd, (dir / "p.yaml").string()};
    if (cmd == "run") args.insert(args.end(), {"--out", (dir / "out").string()});
    const auto r = th::cli(args, th::plugin_env({}));
    EXPECT_EQ(r.exit_code, 0) << cmd << ": " << r.err;
    EXPECT_TRUE(th::has_line(r.err, "warning: " + refusal_line(b))) << cmd << ": " << r.err;
  }
}

INSTANTIATE_TEST_SUITE_P(HostFixtures, HostBrokenPlugin, ::testing::ValuesIn(broken_fixtures()),
                         [](const ::testing::TestParamInfo<Broken>& info) { return info.param.group; });

TEST(HostBrokenPluginUse, UsingARefusedPluginIsAConfigErrorThatNamesItsLibraryAndReason) {
  TempDir dir;
  write_file(dir / "p.yaml", "kinelab: 1\nname: x\nstages:\n  - id: m\n    use: fixture.throwing_ctor\n");
  for (const std::string cmd : {"validate", "run"}) {
    // In the config's folder: a run that went wrong could not write into the source tree.
    const auto r = th::kinelab_in(dir.path(), {cmd, "p.yaml", "--plugin-path", th::fixture_dir("throwing_ctor").string()},
                                  th::plugin_env({}));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    // Its manifest has no declaration (the constructor threw when it was written): the
    // library is known by its file name, kinelab-host_fixture_throwing_ctor.so.
    const Broken b = find_broken("throwing_ctor");
    EXPECT_EQ(th::error_lines(r.err),
              std::vector<std::string>{th::canonical_text(dir / "p.yaml") +
                                       ":5:10: error: plugin 'fixture.throwing_ctor' cannot be used: its library " +
                                       th::fixture_library(b.group, b.library).string() + " was refused: " + b.reason})
        << r.err;
    EXPECT_TRUE(th::has_line(r.err, "warning: " + refusal_line(find_broken("throwing_ctor")))) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(HostBrokenPluginUse, DuplicateNameNamesBothLibrariesAtTheUseLine) {
  TempDir dir;
  write_file(dir / "p.yaml", "kinelab: 1\nname: x\nstages:\n  - id: m\n    use: fixture.duplicate\n");
  const std::string first = th::fixture_library("duplicate", "duplicate_first").string();
  const std::string second = th::fixture_library("duplicate", "duplicate_second").string();
  const std::string expected = th::canonical_text(dir / "p.yaml") +
                               ":5:10: error: plugin 'fixture.duplicate' is provided by two libraries, " + first +
                               " and " + second + "; both are refused, remove one";
  const std::vector<std::vector<std::string>> commands{
      {"validate", (dir / "p.yaml").string()}, {"run", (dir / "p.yaml").string(), "--out", (dir / "out").string()}};
  for (const auto& args : commands) {
    const auto r = th::cli(args, th::plugin_env({th::fixture_dir("duplicate")}));
    EXPECT_EQ(r.exit_code, 2) << args[0] << ": " << r.err;
    EXPECT_EQ(th::error_lines(r.err), std::vector<std::string>{expected}) << args[0] << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
  const auto d = th::cli({"describe", "fixture.duplicate"}, th::plugin_env({th::fixture_dir("duplicate")}));
  EXPECT_EQ(d.exit_code, 2);
  EXPECT_TRUE(th::has_line(d.err, "kinelab: error: plugin 'fixture.duplicate' is provided by two libraries, " + first +
                                      " and " + second + "; both are refused"))
      << d.err;
}

TEST(HostBrokenPluginUse, AFileThatIsNoLibraryIsRefused) {
  TempDir dir;
  write_file(dir / "kinelab-garbage.so", "this is not an ELF file\n");
  write_file(dir / "libkinelab-ignored.so", "not named kinelab-*.so: never opened\n");
  write_file(dir / "kinelab-notes.txt", "not a .so: never opened\n");
  const auto r = th::cli({"plugins", "--json", "--plugin-path", dir.path().string()}, th::plugin_env({}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto flat = th::flatten_json_text(r.out);
  std::vector<std::string> refused_here;
  for (int i = 0; i < std::stoi(flat.at("refused.#")); ++i) {
    const std::string file = flat.at("refused." + std::to_string(i) + ".file");
    if (fs::path(file).parent_path() == fs::weakly_canonical(dir.path())) {
      refused_here.push_back(fs::path(file).filename().string());
      EXPECT_EQ(flat.at("refused." + std::to_string(i) + ".reason").rfind("cannot load the library: ", 0), 0u);
    }
  }
  EXPECT_EQ(refused_here, std::vector<std::string>{"kinelab-garbage.so"});
}

}  // namespace
