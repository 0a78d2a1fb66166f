#pragma once
/// \file
/// A stage's progress (StageContext::progress) as the user sees it: on a terminal, one line
/// rewritten in place (carriage return) at most every 0.1 s and cleared when the stage
/// ends; otherwise a log line at most every kLogInterval plus one at the stage's end. The
/// log file gets the periodic lines in both cases. A call between two updates costs a
/// clock read and a copy of the text, so a plugin may call it once per frame.

#include <chrono>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>

#include <spdlog/logger.h>

namespace kinelab::host {

/// Where progress goes.
struct ProgressOutput {
  /// Rewrite one line on this terminal (stderr is a tty and the console is not --quiet);
  /// nullptr: periodic log lines on `log` instead.
  std::FILE* terminal = nullptr;
  std::shared_ptr<spdlog::logger> log;       ///< console and log file
  std::shared_ptr<spdlog::logger> file_log;  ///< the log file only (may be null)
};

class ProgressReporter {
 public:
  using clock = std::chrono::steady_clock;
  static constexpr clock::duration kTerminalInterval = std::chrono::milliseconds(100);
  static constexpr clock::duration kLogInterval = std::chrono::seconds(5);

  ProgressReporter(std::string stage_id, ProgressOutput output);
  /// `fraction` in 0..1 (negative or NaN: unknown), `text` a short description.
  /// Thread-safe; a call that finds another thread reporting is dropped.
  void report(double fraction, std::string_view text);
  /// Erases the terminal line (before other output on the terminal). Thread-safe.
  void clear_line();
  /// The stage ended: erases the terminal line and logs the last progress once more.
  void finish();
  /// Calls of report() so far.
  unsigned long long calls() const { return calls_; }

 private:
  std::string line() const;
  void log_line(bool to_console);
  void clear_line_locked();

  std::string id_;
  ProgressOutput out_;
  std::mutex mutex_;
  unsigned long long calls_ = 0;
  double fraction_ = -1.0;
  std::string text_;
  bool line_shown_ = false;
  bool logged_latest_ = true;
  clock::time_point next_terminal_{}, next_log_{};
};

}  // namespace kinelab::host
