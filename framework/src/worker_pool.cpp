#include "kinelab/host/worker_pool.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <kinelab/error.hpp>

#include "kinelab/host/cli.hpp"
#include "kinelab/host/trial_process.hpp"

namespace kinelab::host {

WorkerPool::WorkerPool(std::filesystem::path exe, std::size_t size) : exe_(std::move(exe)), size_(std::max<std::size_t>(1, size)) {}

WorkerPool::~WorkerPool() { finish(); }

WorkerPool::Worker& WorkerPool::start_worker() {
  int fds[2];
  // Close-on-exec: a worker started later must not hold another worker's socket, or that
  // worker would never see the end of its input.
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
    throw Error(std::string("cannot make a socket for a trial worker: ") + std::strerror(errno));
  pid_t pid = 0;
  try {
    pid = spawn_worker(exe_, {"kinelab", "trial-worker"}, fds[1]);
  } catch (...) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw;
  }
  ::close(fds[1]);
  ++started_;
  Worker w;
  w.pid = pid;
  w.fd = fds[0];
  workers_.push_back(w);
  return workers_.back();
}

void WorkerPool::prestart(std::size_t count) {
  try {
    while (workers_.size() < std::min(count, size_)) start_worker();
  } catch (const Error&) {
    // start_trial tries again and reports why for the trial it could not run
  }
}

pid_t WorkerPool::start_trial(const TrialRequest& request) {
  const std::string line = encode_trial_request(request);
  while (true) {
    Worker* idle = nullptr;
    for (auto& w : workers_)
      if (w.fd >= 0 && !w.busy) idle = &w;
    if (!idle) {
      const auto live = std::count_if(workers_.begin(), workers_.end(), [](const Worker& w) { return w.fd >= 0; });
      if (static_cast<std::size_t>(live) >= size_) return 0;
      idle = &start_worker();
    }
    if (send_all(idle->fd, line)) {
      idle->busy = true;
      return idle->pid;
    }
    close_socket(*idle);  // it died while idle: reaped by wait(); try another
  }
}

void WorkerPool::close_socket(Worker& w) {
  if (w.fd < 0) return;
  ::close(w.fd);
  w.fd = -1;
}

void WorkerPool::read_replies(Worker& w, std::vector<Ended>& ended) {
  while (w.fd >= 0) {
    char chunk[512];
    const ssize_t n = ::recv(w.fd, chunk, sizeof chunk, MSG_DONTWAIT);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    if (n <= 0) {  // the end: the worker ended (or closed its side)
      close_socket(w);
      break;
    }
    w.input.append(chunk, static_cast<std::size_t>(n));
    for (auto lf = w.input.find('\n'); lf != std::string::npos; lf = w.input.find('\n')) {
      const std::string reply = w.input.substr(0, lf);
      w.input.erase(0, lf + 1);
      if (!w.busy || reply.rfind("exit ", 0) != 0) continue;
      int code = kExitStageFailed;
      try {
        code = std::stoi(reply.substr(5));
      } catch (const std::exception&) {
      }
      ended.push_back({w.pid, W_EXITCODE(code & 0xff, 0)});
      w.busy = false;
      if (++w.trials >= kTrialsPerWorker) close_socket(w);  // recycled: it ends, a fresh one follows
    }
  }
}

std::vector<WorkerPool::Ended> WorkerPool::wait(int timeout_ms, const sigset_t& wait_mask) {
  std::vector<Ended> ended;
  std::vector<pollfd> fds;
  for (const auto& w : workers_)
    if (w.fd >= 0) fds.push_back({w.fd, POLLIN, 0});
  timespec limit{timeout_ms / 1000, (timeout_ms % 1000) * 1000000L};
  // Signals are blocked outside this call, so one that arrives just before it is not
  // missed: ppoll unblocks them atomically (SIGCHLD says a worker ended).
  const int n = ::ppoll(fds.data(), fds.size(), timeout_ms < 0 ? nullptr : &limit, &wait_mask);
  if (n > 0)
    for (const auto& p : fds)
      if (p.revents)
        for (auto& w : workers_)
          if (w.fd == p.fd) read_replies(w, ended);
  // Workers that ended: what they replied before counts; a trial they were running ends
  // with the way the process ended (e.g. killed by SIGSEGV).
  for (auto it = workers_.begin(); it != workers_.end();) {
    int status = 0;
    const pid_t r = ::waitpid(it->pid, &status, WNOHANG);
    if (r != it->pid) {
      ++it;
      continue;
    }
    read_replies(*it, ended);
    if (it->busy) ended.push_back({it->pid, status});
    close_socket(*it);
    it = workers_.erase(it);
  }
  return ended;
}

void WorkerPool::close_idle() {
  for (auto& w : workers_)
    if (!w.busy) close_socket(w);
}

void WorkerPool::signal_busy(int signal) {
  for (const auto& w : workers_)
    if (w.busy) ::kill(w.pid, signal);
}

void WorkerPool::finish() {
  for (auto& w : workers_) close_socket(w);
  for (const auto& w : workers_) {
    int status = 0;
    while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  workers_.clear();
}

std::size_t WorkerPool::busy() const {
  return static_cast<std::size_t>(std::count_if(workers_.begin(), workers_.end(), [](const Worker& w) { return w.busy; }));
}

}  // namespace kinelab::host
