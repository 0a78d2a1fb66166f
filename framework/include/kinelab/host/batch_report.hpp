#pragma once
/// \file
/// A batch's records: DIR/batch.json (every trial's status, time and error) and
/// DIR/summary.csv (one row per trial with the config's summary values), both written
/// atomically; and what a trial folder's run.json / summary.json say.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace kinelab::host {

/// One trial's outcome.
struct TrialOutcome {
  std::string trial;
  std::string status = "not_run";  ///< ok, failed, interrupted, not_run, running
  bool reused = false;             ///< ok from an earlier run (unchanged inputs, complete outputs)
  double wall_s = 0.0;             ///< the trial's wall-clock time in its worker, from request to reply (0 when reused or not run)
  double run_s = 0.0;              ///< run.json duration_s: the pipeline, all stages
  double stages_s = 0.0;           ///< the sum of the stages' duration_s
  std::string exit;                ///< "exit 0", "killed by SIGSEGV", empty when not run
  std::string error;               ///< when not ok
  std::string fingerprint;         ///< run.json's
  long worker = 0;                 ///< the pid of the trial worker that ran it (0 when reused or not run)
};

/// What a batch run (or a merge) records in batch.json.
struct BatchRecord {
  std::string config_file, config_sha256, trials_file;
  std::string started_utc;
  std::string status = "running";  ///< running, ok (every trial ok), failed (some trial not ok), interrupted
  std::string shard;               ///< "K/N", empty for the whole table
  int jobs = 0;
  std::size_t workers_started = 0;  ///< trial worker processes started (a crash or a recycle starts one more)
  double duration_s = 0.0;
  std::vector<TrialOutcome> trials;  ///< in the order of the trials table
};

std::string batch_json(const BatchRecord& record);
/// Reads a batch.json written by batch_json (for --merge); throws ConfigError when unreadable.
BatchRecord read_batch_json(const std::filesystem::path& file);

/// What DIR/<trial>/run.json says, when it exists and parses.
struct RunJsonFacts {
  std::string status, error, fingerprint;
  double duration_s = 0.0, stages_s = 0.0;
  /// Every artifact is present with the recorded size and SHA-256.
  bool artifacts_intact = false;
};
std::optional<RunJsonFacts> read_run_json(const std::filesystem::path& run_json, bool check_artifacts);

/// summary.csv: `trial,status,<names...>`, one row per outcome, values from each ok
/// trial's summary.json (shortest round-trip text; empty when the trial has none).
std::string summary_csv(const std::vector<TrialOutcome>& outcomes, const std::vector<std::string>& names,
                        const std::filesystem::path& out_dir);

}  // namespace kinelab::host
