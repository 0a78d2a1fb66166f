// Progress of a stage (StageContext::progress): one line rewritten in place on a terminal
// (stderr a pseudo-terminal, through `script`), periodic log lines and no carriage return
// in a pipe; rate-limited however often the stage calls it.
#include <gtest/gtest.h>

#include <regex>

#include "host_test_helpers.hpp"

namespace {

namespace th = kinelab::test::host;
using kinelab::test::read_file;
using kinelab::test::TempDir;
using kinelab::test::write_file;

// fixture.slow runs 0.6 s, calling progress() for every line it writes.
const std::string kPipeline =
    "kinelab: 1\n"
    "name: progress\n"
    "stages:\n"
    "  - {id: slow, use: fixture.slow, with: {duration_s: 0.6}}\n";

const std::regex kProgressLine(R"(\[slow\] [0-9]{1,3}% file [0-9]+ line [0-9]+)");

std::size_t count_matches(const std::string& text, const std::regex& re) {
  return static_cast<std::size_t>(std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator()));
}

/// How often fixture.slow says it called progress().
unsigned long long progress_calls(const std::string& log) {
  std::smatch m;
  static const std::regex re(R"(progress called ([0-9]+) times)");
  return std::regex_search(log, m, re) ? std::stoull(m[1].str()) : 0;
}

TEST(HostRunProgress, PipeGetsPeriodicLogLinesWithoutCarriageReturns) {
  TempDir dir;
  write_file(dir / "p.yaml", kPipeline);
  const auto r = th::cli({"run", (dir / "p.yaml").string(), "--out", (dir / "out").string()},
                         th::plugin_env({th::fixture_dir("good")}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
  // Thousands of calls, but one line when progress starts and one at the stage's end
  // (a log line at most every 5 s; the stage runs 0.6 s).
  EXPECT_GE(progress_calls(r.err), 1000u) << r.err;
  EXPECT_EQ(count_matches(r.err, kProgressLine), 2u) << r.err;
  EXPECT_NE(r.err.find("[slow] 0% file 1 line 0"), std::string::npos) << r.err;
  EXPECT_EQ(count_matches(read_file(dir / "out/run.log"), kProgressLine), 2u);
}

TEST(HostRunProgress, TerminalGetsOneLineRewrittenInPlace) {
  TempDir dir;
  write_file(dir / "p.yaml", kPipeline);
  // `script` runs the CLI with a pseudo-terminal as stdin, stdout and stderr and copies what
  // it prints to its own stdout.
  const std::string command = "'" + th::isolated_cli().string() + "' run '" + (dir / "p.yaml").string() + "' --out '" +
                              (dir / "out").string() + "'";
  const auto r = kinelab::test::run({"script", "-q", "-e", "-c", command, "/dev/null"},
                                    th::plugin_env({th::fixture_dir("good")}));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  // Rewrites: carriage return, the line, erase to the end of the line. At most one per
  // 0.1 s over 0.6 s, and at least the first.
  const std::regex rewrite(R"(\r\[slow\] [0-9]{1,3}% file [0-9]+ line [0-9]+\x1b\[K)");
  const auto rewrites = count_matches(r.out, rewrite);
  EXPECT_GE(rewrites, 2u) << r.out;
  EXPECT_LE(rewrites, 8u) << r.out;
  EXPECT_GE(progress_calls(r.out), 1000u) << r.out;
  // Cleared before the stage's next log line and at its end.
  EXPECT_NE(r.out.find("\r\x1b[K"), std::string::npos);
  // No progress log lines on the terminal (the line replaces them) ...
  EXPECT_EQ(count_matches(r.out, std::regex(R"(\] \[slow\] [0-9]{1,3}% file)")), 0u) << r.out;
  // ... but run.log has them.
  EXPECT_EQ(count_matches(read_file(dir / "out/run.log"), kProgressLine), 2u);
}

}  // namespace
