#include "io_fixture.hpp"

#include "support/test_support.hpp"

namespace kinelab::test {

std::vector<std::string> log_text(const testing::TestContext& ctx) {
  const char* names[] = {"invalid", "debug", "info", "warn", "error"};
  std::vector<std::string> lines;
  for (const auto& l : ctx.log_lines()) lines.push_back(std::string(names[static_cast<int>(l.level)]) + ": " + l.message);
  return lines;
}

std::vector<std::string> artifact_names(const testing::TestContext& ctx) {
  std::vector<std::string> names;
  for (const auto& a : ctx.artifacts()) names.push_back(a.name);
  return names;
}

std::filesystem::path io_data(const std::string& name) { return source_dir() / "tests" / "io" / "data" / name; }

}  // namespace kinelab::test
