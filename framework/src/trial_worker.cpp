#include "kinelab/host/trial_worker.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "kinelab/host/cli.hpp"
#include "kinelab/host/plugin_registry.hpp"
#include "kinelab/host/stop_signal.hpp"
#include "kinelab/host/trial_process.hpp"

namespace kinelab::host {
namespace {

void append_escaped(std::string& out, const std::string& field) {
  for (const char c : field) {
    if (c == '\\') out += "\\\\";
    else if (c == '\t') out += "\\t";
    else if (c == '\n') out += "\\n";
    else out += c;
  }
}

/// Lines from a file descriptor (the socket from the batch).
class LineReader {
 public:
  explicit LineReader(int fd) : fd_(fd) {}
  /// The next line without its LF; nullopt at the end of the input (or a read error).
  std::optional<std::string> next() {
    while (true) {
      if (const auto lf = buffer_.find('\n'); lf != std::string::npos) {
        std::string line = buffer_.substr(0, lf);
        buffer_.erase(0, lf + 1);
        return line;
      }
      char chunk[4096];
      const ssize_t n = ::read(fd_, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return std::nullopt;
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }

 private:
  int fd_;
  std::string buffer_;
};

void flush_all() {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(stdout);
  std::fflush(stderr);
}

}  // namespace

std::string encode_trial_request(const TrialRequest& request) {
  std::string line;
  append_escaped(line, request.log_file.string());
  for (const auto& a : request.args) {
    line += '\t';
    append_escaped(line, a);
  }
  return line + "\n";
}

TrialRequest decode_trial_request(const std::string& line) {
  std::vector<std::string> fields(1);
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '\t') {
      fields.emplace_back();
    } else if (c == '\\') {
      if (++i == line.size()) throw std::invalid_argument("a trial request ends in a lone backslash");
      const char e = line[i];
      if (e == '\\') fields.back() += '\\';
      else if (e == 't') fields.back() += '\t';
      else if (e == 'n') fields.back() += '\n';
      else throw std::invalid_argument(std::string("a trial request has an unknown escape '\\") + e + "'");
    } else if (c == '\n') {
      throw std::invalid_argument("a trial request holds a raw line feed");
    } else {
      fields.back() += c;
    }
  }
  if (fields.front().empty()) throw std::invalid_argument("a trial request names no log file");
  if (fields.size() < 2) throw std::invalid_argument("a trial request has no arguments");
  TrialRequest r;
  r.log_file = fields.front();
  r.args.assign(fields.begin() + 1, fields.end());
  return r;
}

int run_trial_worker(int argc, char**) {
  if (argc != 1) {
    std::cerr << "kinelab: error: 'trial-worker' is started by 'kinelab batch' and takes no arguments\n";
    return kExitUsage;
  }
  if (::isatty(STDIN_FILENO)) {
    std::cerr << "kinelab: error: 'trial-worker' is started by 'kinelab batch', which sends it trials; use 'kinelab batch'\n";
    return kExitUsage;
  }
  // The socket moves off standard input (close-on-exec: no program a stage starts holds it,
  // so the batch sees this process end); stdin becomes /dev/null, as a trial process had.
  const int channel = ::fcntl(STDIN_FILENO, F_DUPFD_CLOEXEC, 3);
  const int saved_out = ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3);
  const int saved_err = ::fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 3);
  const int null = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (channel < 0 || saved_out < 0 || saved_err < 0 || null < 0 || ::dup2(null, STDIN_FILENO) < 0) {
    std::cerr << "kinelab: error: trial-worker: cannot set up its files: " << std::strerror(errno) << "\n";
    return kExitStageFailed;
  }
  ::close(null);
  install_stop_handlers();  // a stop while idle is seen before the next trial, not a sudden end
  follow_batch_parent();
  // Kept from trial to trial (libraries loaded). The default folders, which every run scans
  // first, are scanned now, while the batch checks its trials; a trial scans the rest of
  // its folders (config, --plugin-path) in its own order, as `kinelab run` does.
  PluginRegistry registry;
  for (const auto& sp : PluginRegistry::default_search_paths()) registry.scan(sp);
  LineReader in(channel);
  while (const auto line = in.next()) {
    if (stop_requested()) return kExitInterrupted;  // asked to stop while idle: no new trial
    TrialRequest request;
    try {
      request = decode_trial_request(*line);
    } catch (const std::invalid_argument& e) {
      std::cerr << "kinelab: error: trial-worker: " << e.what() << "\n";
      return kExitUsage;
    }
    const int log = ::open(request.log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    int status = kExitStageFailed;
    if (log < 0) {
      std::cerr << "kinelab: error: trial-worker: cannot open " << request.log_file.string() << ": "
                << std::strerror(errno) << "\n";
    } else {
      flush_all();
      ::dup2(log, STDOUT_FILENO);
      ::dup2(log, STDERR_FILENO);
      ::close(log);
      status = run_cli_command(request.args, registry);
      flush_all();
      ::dup2(saved_out, STDOUT_FILENO);
      ::dup2(saved_err, STDERR_FILENO);
    }
    if (!send_all(channel, "exit " + std::to_string(status) + "\n")) return status;  // the batch is gone
    if (stop_requested()) return kExitInterrupted;
  }
  return kExitOk;
}

}  // namespace kinelab::host
