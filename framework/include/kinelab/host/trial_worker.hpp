#pragma once
/// \file
/// A batch's trial worker: a long-lived `kinelab trial-worker` process (hidden command of
/// the same executable) that runs the trials the batch sends it one at a time, in-process,
/// through the code path of `kinelab run` (run_cli_command in cli.hpp), keeping its plugin
/// registry (the scan, the loaded libraries) from one trial to the next.
///
/// Protocol, over the socket the batch hands the worker as its standard input:
///   batch -> worker, one line per trial:  LOG_FILE TAB ARG TAB ARG ... LF
///     LOG_FILE is the trial's log (.batch/logs/<trial>.log); the ARGs are the arguments
///     of `kinelab` for the trial, starting with "run". In every field a backslash is
///     written "\\", a tab "\t", a line feed "\n".
///   worker -> batch, one line per trial, when it has ended:  "exit N" LF
///     N is the exit status `kinelab run` would have ended with.
/// For the trial the worker points its standard output and error at LOG_FILE (appended),
/// so the log gets what the trial printed, and back at the batch's stderr after it.
/// The worker ends (exit 0) at the end of its input: the batch closes the socket when it
/// has no trial left for it, when it stops, or after kTrialsPerWorker trials. A worker asked
/// to stop (SIGINT, SIGTERM) finishes the trial it runs as `kinelab run` would (run.json
/// "interrupted", exit 130), replies, and ends with status 130 without starting another, so
/// a stop never carries over into a later trial. A plugin that crashes takes the worker
/// down; the batch records the signal for the trial it ran and starts a fresh worker.

#include <filesystem>
#include <string>
#include <vector>

namespace kinelab::host {

/// Trials one worker runs before the batch replaces it by a fresh process: bounds what a
/// plugin that leaks (memory, file descriptors, threads) can accumulate.
inline constexpr int kTrialsPerWorker = 100;

/// One trial as the batch sends it.
struct TrialRequest {
  std::filesystem::path log_file;
  std::vector<std::string> args;  ///< the arguments of `kinelab`, from "run" on
};

/// The request line, LF included.
std::string encode_trial_request(const TrialRequest& request);
/// Reads a line made by encode_trial_request (without its LF); throws std::invalid_argument
/// when it is not one (no field, a bad escape).
TrialRequest decode_trial_request(const std::string& line);

/// `kinelab trial-worker`: the worker's main loop over its standard input (see above).
int run_trial_worker(int argc, char** argv);

}  // namespace kinelab::host
