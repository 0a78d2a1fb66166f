// The committed sample data is exactly what its generator makes: scripts/make_sample_data.py
// run into a temporary folder reproduces every file of data/hurdling/ byte for byte, and
// nothing else.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include "sample_data_files.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;

std::set<std::string> relative_files(const fs::path& root) {
  std::set<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file()) files.insert(fs::relative(entry.path(), root).generic_string());
  return files;
}

/// "line N" of the first difference, or "" when equal.
std::string first_difference(const std::string& a, const std::string& b) {
  if (a == b) return "";
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ga = static_cast<bool>(std::getline(sa, la));
    const bool gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga || !gb || la != lb)
      return "line " + std::to_string(line) + ": committed '" + (ga ? la : "<end>") + "', regenerated '" +
             (gb ? lb : "<end>") + "'";
  }
}

TEST(SampleDataRegeneration, GeneratorReproducesTheCommittedFilesByteForByte) {
  const fs::path committed = kinelab::test::sample_data_dir();
  ASSERT_TRUE(fs::exists(committed / "left.csv")) << committed;
  kinelab::test::TempDir tmp;
  const fs::path out = tmp / "hurdling";
  const auto result = kinelab::test::run(
      {kinelab::test::python(), (kinelab::test::source_dir() / "scripts" / "make_sample_data.py").string(), "--out",
       out.string()});
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;

  const auto committed_files = relative_files(committed);
  const auto generated_files = relative_files(out);
  EXPECT_EQ(committed_files, generated_files);
  EXPECT_GE(generated_files.size(), 11u);
  for (const auto& name : generated_files) {
    if (!committed_files.count(name)) continue;
    const std::string diff =
        first_difference(kinelab::test::read_file(committed / name), kinelab::test::read_file(out / name));
    EXPECT_EQ(diff, "") << name << " differs from its regeneration; rerun scripts/make_sample_data.py";
  }
}

}  // namespace
