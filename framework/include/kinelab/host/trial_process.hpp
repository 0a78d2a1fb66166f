#pragma once
/// \file
/// A batch's trial worker as a child process: the kinelab executable itself, started with
/// posix_spawn and an argument vector (no shell), so a plugin that crashes takes down its
/// worker (and the trial it ran) only; trial_worker.hpp has what it runs.

#include <filesystem>
#include <string>
#include <sys/types.h>
#include <vector>

namespace kinelab::host {

/// The running program's path (the target of /proc/self/exe), for scripts that start it.
std::filesystem::path own_executable();

/// Starts `exe` with `args` (args[0] is the program name), `channel` (the worker's end of a
/// socket) as its stdin, this process's stderr as its stdout and stderr, default handling
/// of SIGINT, SIGTERM and SIGPIPE, no signal blocked, and KINELAB_BATCH_PARENT=<this pid>
/// in its environment. Returns its pid; throws kinelab::Error when it cannot start.
pid_t spawn_worker(const std::filesystem::path& exe, const std::vector<std::string>& args, int channel);

/// Sends all of `text` on the socket between the batch and a worker (retrying short sends
/// and EINTR; no SIGPIPE when the other end is gone); false when it cannot.
bool send_all(int fd, const std::string& text);

/// "exit 1", "killed by SIGSEGV" for a waitpid status.
std::string describe_wait_status(int status);

/// In a trial worker or trial process (KINELAB_BATCH_PARENT set): asks the kernel to send SIGTERM when the
/// batch that started it dies, so a batch killed with SIGKILL leaves no trial running on.
/// Does nothing in a process not started by a batch.
void follow_batch_parent();

}  // namespace kinelab::host
