// The bad-input corpus: every line of cases.tsv runs its config through the CLI (validate,
// or run into a fresh output folder) and must end with the expected exit status (never a
// signal), print the expected fragment (which names the file, and the line where there is
// one) and leave the input file unchanged (SHA-256 before and after).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "kinelab/host/sha256.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = kinelab::test::source_dir() / "tests/bad_inputs";

struct BadInput {
  std::string file;      ///< the malformed input, relative to kCorpus
  std::string config;    ///< the config that feeds it, relative to kCorpus
  std::string command;   ///< validate or run
  int exit_code = 0;     ///< expected exit status
  std::string fragment;  ///< expected in stderr (or stdout); {file} = the file's absolute path
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.file; }

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, '\t')) cells.push_back(cell);
  return cells;
}

std::vector<BadInput> load_cases() {
  std::ifstream in(kCorpus / "cases.tsv");
  std::vector<BadInput> cases;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {  // the column names
      header = false;
      continue;
    }
    const auto cells = split_tabs(line);
    if (cells.size() != 5) throw std::runtime_error("cases.tsv: expected 5 tab-separated cells in: " + line);
    cases.push_back({cells[0], cells[1], cells[2], std::stoi(cells[3]), cells[4]});
  }
  return cases;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

class BadInputs : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputs, ExitStatusMessageNamingTheFileNoCrashInputUnchanged) {
  const BadInput& c = GetParam();
  const fs::path file = fs::weakly_canonical(kCorpus / c.file);
  ASSERT_TRUE(fs::exists(file)) << file;
  ASSERT_TRUE(fs::exists(kCorpus / c.config)) << c.config;
  const std::string before = kinelab::host::sha256_file(file);
  kinelab::test::TempDir out;
  std::vector<std::string> args{c.command, (kCorpus / c.config).string()};
  if (c.command == "run") args.insert(args.end(), {"--out", (out / "out").string(), "--threads", "2"});
  const auto r = kinelab::test::run_kinelab(args);
  EXPECT_LT(r.exit_code, 128) << "ended by signal " << r.exit_code - 128 << "\n" << r.err;
  EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
  const std::string fragment = replace_all(c.fragment, "{file}", file.string());
  EXPECT_NE((r.err + r.out).find(fragment), std::string::npos) << "expected: " << fragment << "\nstderr:\n" << r.err;
  EXPECT_EQ(kinelab::host::sha256_file(file), before) << file << " was modified";
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInputs, ::testing::ValuesIn(load_cases()),
                         [](const ::testing::TestParamInfo<BadInput>& info) {
                           std::string name = fs::path(info.param.file).replace_extension().string();
                           for (auto& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
