#pragma once
/// \file
/// The batch's side of its trial workers (trial_worker.hpp has the protocol): up to N
/// `kinelab trial-worker` processes, each with a socket; a trial goes to an idle worker,
/// a worker is started when none is idle and fewer than N live, and one that has run
/// kTrialsPerWorker trials is sent away (its socket closed) and replaced when needed.
/// A worker that dies (a crashing plugin) ends the trial it was running with its wait
/// status; the next trial gets a fresh worker.

#include <signal.h>
#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "kinelab/host/trial_worker.hpp"

namespace kinelab::host {

class WorkerPool {
 public:
  /// Workers are `exe trial-worker`, at most `size` at a time.
  WorkerPool(std::filesystem::path exe, std::size_t size);
  /// Closes every socket and waits for every worker (finish()).
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Starts workers now, up to `size` and at most `count` in all (a batch starts them
  /// while it checks its trials). A worker that cannot start is left to start_trial.
  void prestart(std::size_t count);

  /// Hands `request` to an idle worker, starting one if none is idle and fewer than `size`
  /// live. Returns the worker's pid, 0 when every worker is busy; throws kinelab::Error
  /// when a worker cannot be started.
  pid_t start_trial(const TrialRequest& request);

  /// A trial that ended: the worker that ran it and a waitpid-style status, the
  /// worker's reply as an exit status (W_EXITCODE) or, when it died during the trial,
  /// how the process ended.
  struct Ended {
    pid_t worker = 0;
    int status = 0;
  };
  /// Waits until a trial ends, a worker ends, a signal not blocked in `wait_mask` arrives,
  /// or `timeout_ms` passes (-1: no limit); returns the trials that ended.
  std::vector<Ended> wait(int timeout_ms, const sigset_t& wait_mask);

  /// Idle workers end (their sockets are closed): nothing more will be sent to them.
  void close_idle();
  /// Sends `signal` to every worker running a trial.
  void signal_busy(int signal);
  /// Closes every socket and waits for every worker to end.
  void finish();

  std::size_t busy() const;
  /// Workers started so far.
  std::size_t started() const { return started_; }

 private:
  struct Worker {
    pid_t pid = 0;
    int fd = -1;  ///< the batch's end of the socket; -1 once closed
    std::string input;
    int trials = 0;
    bool busy = false;
  };
  Worker& start_worker();
  void read_replies(Worker& w, std::vector<Ended>& ended);
  void close_socket(Worker& w);

  std::filesystem::path exe_;
  std::size_t size_;
  std::vector<Worker> workers_;  ///< every worker not yet reaped
  std::size_t started_ = 0;
};

}  // namespace kinelab::host
