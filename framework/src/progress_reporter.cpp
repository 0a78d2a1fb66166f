#include "kinelab/host/progress_reporter.hpp"

#include <cmath>

namespace kinelab::host {

ProgressReporter::ProgressReporter(std::string stage_id, ProgressOutput output)
    : id_(std::move(stage_id)), out_(std::move(output)) {}

std::string ProgressReporter::line() const {
  std::string s = "[" + id_ + "]";
  if (fraction_ >= 0.0) {
    const double percent = std::floor(std::min(fraction_, 1.0) * 100.0);
    s += " " + std::to_string(static_cast<int>(percent)) + "%";
  }
  if (!text_.empty()) s += " " + text_;
  return s;
}

void ProgressReporter::log_line(bool to_console) {
  const std::string text = line();
  if (to_console && out_.log) out_.log->info("{}", text);
  else if (out_.file_log) out_.file_log->info("{}", text);
  logged_latest_ = true;
}

void ProgressReporter::report(double fraction, std::string_view text) {
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return;
  ++calls_;
  fraction_ = std::isnan(fraction) ? -1.0 : fraction;
  text_.assign(text.substr(0, 100));  // one short line; reuses the string's storage
  logged_latest_ = false;
  const auto now = clock::now();
  if (now >= next_log_) {
    log_line(out_.terminal == nullptr);
    next_log_ = now + kLogInterval;
  }
  if (out_.terminal && now >= next_terminal_) {
    const std::string s = "\r" + line() + "\x1b[K";  // carriage return, text, erase the rest
    std::fwrite(s.data(), 1, s.size(), out_.terminal);
    std::fflush(out_.terminal);
    line_shown_ = true;
    next_terminal_ = now + kTerminalInterval;
  }
}

void ProgressReporter::clear_line_locked() {
  if (!line_shown_) return;
  std::fputs("\r\x1b[K", out_.terminal);
  std::fflush(out_.terminal);
  line_shown_ = false;
}

void ProgressReporter::clear_line() {
  std::lock_guard lock(mutex_);
  clear_line_locked();
}

void ProgressReporter::finish() {
  std::lock_guard lock(mutex_);
  clear_line_locked();
  // The end of the stage: where its progress stood, unless that line was just logged.
  if (calls_ > 0 && !logged_latest_) log_line(out_.terminal == nullptr);
}

}  // namespace kinelab::host
