// The layering rules of the project, checked on the source tree:
//  - plugins/ and sdk/ include no framework header (kinelab/host/... or a path into framework/);
//  - sdk/ includes nothing of the host's dependencies that the SDK does not carry (yaml-cpp,
//    spdlog) and links nothing of the host;
//  - the host (framework/) names no stock plugin: it knows plugins only by discovery.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>

#include "host_test_helpers.hpp"

namespace {

namespace fs = std::filesystem;
using kinelab::test::read_file;
using kinelab::test::source_dir;

bool is_source(const fs::path& p) {
  static const std::set<std::string> ext{".cpp", ".hpp", ".h", ".cc", ".hh", ".cxx", ".in"};
  return ext.count(p.extension().string()) != 0;
}

std::vector<fs::path> files_in(const fs::path& dir, bool (*keep)(const fs::path&)) {
  std::vector<fs::path> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && keep(e.path())) out.push_back(e.path());
  return out;
}

/// "file:line: text" for every #include line of `files` whose target matches `bad`.
std::vector<std::string> bad_includes(const std::vector<fs::path>& files, const std::regex& bad) {
  static const std::regex include_re(R"(^\s*#\s*include\s*[<"]([^>"]+)[>"])");
  std::vector<std::string> out;
  for (const auto& f : files) {
    std::ifstream in(f);
    int n = 0;
    for (std::string line; std::getline(in, line);) {
      ++n;
      std::smatch m;
      if (std::regex_search(line, m, include_re) && std::regex_search(m[1].str(), bad))
        out.push_back(f.string() + ":" + std::to_string(n) + ": " + line);
    }
  }
  return out;
}

const std::regex kFrameworkHeader(R"((^|/)kinelab/host/|(^|/)framework/)");

TEST(HostArchitecture, PluginsIncludeNoFrameworkHeader) {
  const auto files = files_in(source_dir() / "plugins", is_source);
  ASSERT_FALSE(files.empty()) << "no plugin sources found under " << source_dir() / "plugins";
  EXPECT_EQ(bad_includes(files, kFrameworkHeader), std::vector<std::string>{});
}

TEST(HostArchitecture, SdkIncludesNothingOfTheHost) {
  const auto files = files_in(source_dir() / "sdk", is_source);
  ASSERT_FALSE(files.empty());
  EXPECT_EQ(bad_includes(files, kFrameworkHeader), std::vector<std::string>{});
  // The host's own libraries stay out of the SDK (spdlog lives in the host only).
  EXPECT_EQ(bad_includes(files, std::regex(R"(^(spdlog|yaml-cpp|fmt)/)")), std::vector<std::string>{});
  // The SDK's CMake links nothing of the host.
  for (const auto& f : files_in(source_dir() / "sdk", [](const fs::path& p) {
         return p.filename() == "CMakeLists.txt" || p.extension() == ".cmake" || p.extension() == ".in";
       })) {
    const std::string text = read_file(f);
    EXPECT_EQ(text.find("kinelab_host"), std::string::npos) << f;
    EXPECT_EQ(text.find("framework"), std::string::npos) << f;
    EXPECT_EQ(text.find("spdlog"), std::string::npos) << f;
  }
}

TEST(HostArchitecture, TheRuleCatchesAFrameworkInclude) {
  // The checker itself: a file with such an include is reported.
  kinelab::test::TempDir dir;
  kinelab::test::write_file(dir / "bad.cpp", "#include <kinelab/kinelab.hpp>\n  #  include \"kinelab/host/cli.hpp\"\n");
  kinelab::test::write_file(dir / "bad2.cpp", "#include \"../../framework/src/cli.cpp\"\n");
  EXPECT_EQ(bad_includes({dir / "bad.cpp", dir / "bad2.cpp"}, kFrameworkHeader).size(), 2u);
}

/// Stock plugin names: "<family>.<name>" from every plugins/<family>/<name>/ folder, plus
/// every `.name = "x.y"` a plugin source declares.
std::set<std::string> stock_plugin_names() {
  std::set<std::string> names;
  const fs::path root = source_dir() / "plugins";
  for (const auto& family : fs::directory_iterator(root)) {
    if (!family.is_directory()) continue;
    for (const auto& plugin : fs::directory_iterator(family.path()))
      if (plugin.is_directory())
        names.insert(family.path().filename().string() + "." + plugin.path().filename().string());
  }
  static const std::regex name_re(R"(\.name\s*=\s*"([a-z][a-z0-9_]*\.[a-z][a-z0-9_]*)\")");
  for (const auto& f : files_in(root, is_source)) {
    const std::string text = read_file(f);
    for (std::sregex_iterator it(text.begin(), text.end(), name_re), end; it != end; ++it) names.insert((*it)[1].str());
  }
  return names;
}

TEST(HostArchitecture, HostNamesNoStockPlugin) {
  const auto names = stock_plugin_names();
  ASSERT_FALSE(names.empty());
  std::vector<std::string> found;
  for (const auto& f : files_in(source_dir() / "framework", [](const fs::path& p) {
         return is_source(p) || p.filename() == "CMakeLists.txt";
       })) {
    const std::string text = read_file(f);
    for (const auto& name : names) {
      // A whole name, not part of a longer identifier ("export.csv" but not "myexport.csv2").
      const std::regex whole("(^|[^A-Za-z0-9_.])" + std::regex_replace(name, std::regex(R"(\.)"), R"(\.)") +
                             "($|[^A-Za-z0-9_])");
      if (std::regex_search(text, whole)) found.push_back(f.string() + " names '" + name + "'");
    }
  }
  EXPECT_EQ(found, std::vector<std::string>{});
}

}  // namespace
