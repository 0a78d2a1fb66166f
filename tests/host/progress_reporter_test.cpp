// ProgressReporter: rate-limited, so a million calls cost little and print two lines; on a
// terminal one line rewritten in place and erased at the end.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>

#include <spdlog/sinks/ostream_sink.h>

#include "kinelab/host/progress_reporter.hpp"

namespace {

using kinelab::host::ProgressOutput;
using kinelab::host::ProgressReporter;

std::shared_ptr<spdlog::logger> logger_into(std::ostringstream& text) {
  auto log = std::make_shared<spdlog::logger>("progress-test", std::make_shared<spdlog::sinks::ostream_sink_st>(text));
  log->set_pattern("%v");
  return log;
}

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

TEST(ProgressReporter, AMillionCallsGiveTheFirstLineAndTheEndLine) {
  std::ostringstream text;
  ProgressOutput out;
  out.log = logger_into(text);
  ProgressReporter p("stage", out);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 1'000'000; ++i) p.report(i / 1e6, "frame");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(p.calls(), 1'000'000u);
  EXPECT_EQ(text.str(), "[stage] 0% frame\n");  // the next log line is due 5 s later
  p.finish();
  EXPECT_EQ(text.str(), "[stage] 0% frame\n[stage] 99% frame\n");
  // Measured about 0.05 s (a clock read and a short string copy per call); 2 s leaves room
  // for a loaded CI machine and still fails if each call formatted or printed a line.
  EXPECT_LT(seconds, 2.0);
}

TEST(ProgressReporter, TerminalLineIsRewrittenAndErased) {
  std::FILE* terminal = std::tmpfile();
  ASSERT_NE(terminal, nullptr);
  std::ostringstream file_log_text;
  ProgressOutput out;
  out.terminal = terminal;
  out.file_log = logger_into(file_log_text);
  ProgressReporter p("sync", out);
  p.report(0.5, "camera 1");
  p.report(0.6, "camera 2");  // within 0.1 s of the first: not shown
  p.finish();
  std::rewind(terminal);
  char buf[256] = {};
  const std::size_t n = std::fread(buf, 1, sizeof buf - 1, terminal);
  std::fclose(terminal);
  EXPECT_EQ(std::string(buf, n), "\r[sync] 50% camera 1\x1b[K\r\x1b[K");
  // The log file still gets the first line and the end.
  EXPECT_EQ(file_log_text.str(), "[sync] 50% camera 1\n[sync] 60% camera 2\n");
  EXPECT_EQ(lines(file_log_text.str()), 2u);
}

TEST(ProgressReporter, UnknownFractionShowsTheTextOnly) {
  std::ostringstream text;
  ProgressOutput out;
  out.log = logger_into(text);
  ProgressReporter p("read", out);
  p.report(-1.0, "12 MB read");
  EXPECT_EQ(text.str(), "[read] 12 MB read\n");
  p.finish();  // the latest was logged already: no second line
  EXPECT_EQ(text.str(), "[read] 12 MB read\n");
}

}  // namespace
