#include "config_error_check.hpp"

#include <gtest/gtest.h>

#include "host_test_helpers.hpp"

namespace kinelab::test::host {

namespace {

std::string substitute(std::string line, const std::string& file, const std::string& dir) {
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"{file}", file}, {"{dir}", dir}})
    for (auto pos = line.find(key); pos != std::string::npos; pos = line.find(key, pos + value.size()))
      line.replace(pos, key.size(), value);
  return line;
}

}  // namespace

void expect_config_errors(const ConfigCase& c) {
  TempDir dir;
  write_file(dir / "p.yaml", c.config);
  for (const auto& [name, text] : c.extra_files) write_file(dir / name, text);
  const std::string file = canonical_text(dir / "p.yaml");
  const std::string folder = canonical_text(dir.path());
  std::vector<std::string> expected;
  for (const auto& e : c.errors) expected.push_back(substitute(e, file, folder));

  std::vector<std::string> validate{"validate", (dir / "p.yaml").string()};
  std::vector<std::string> run{"run", (dir / "p.yaml").string(), "--out", (dir / "out").string()};
  for (auto* args : {&validate, &run}) {
    args->insert(args->end(), c.extra_args.begin(), c.extra_args.end());
    const auto r = cli(*args, plugin_env({fixture_dir("good")}));
    SCOPED_TRACE("kinelab " + args->front());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(error_lines(r.err), expected) << "stderr:\n" << r.err;
    EXPECT_EQ(r.out, "");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out")) << "run wrote an output folder for an invalid config";
}

}  // namespace kinelab::test::host
