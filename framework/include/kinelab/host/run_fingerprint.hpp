#pragma once
/// \file
/// What a run's results depend on, as one SHA-256: the host version, the config's bytes,
/// the variables it used, every parameter after defaults, --set and variables, each stage's
/// plugin (name, version, SHA-256 of its library) and the SHA-256 of every input file.
/// run.json records it; `kinelab batch` reuses a trial whose recorded fingerprint equals
/// the one it computes now (docs/batch.md#reruns).

#include <filesystem>
#include <future>
#include <thread>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "kinelab/host/pipeline_validator.hpp"

namespace kinelab::host {

/// SHA-256 of files, computed once per file while its size and modification time stay.
class FileHashCache {
 public:
  /// Hex SHA-256 of `file`; "missing" when it cannot be read.
  std::string sha256(const std::filesystem::path& file);

 private:
  struct Entry {
    std::uintmax_t bytes = 0;
    std::filesystem::file_time_type mtime{};
    std::string sha256;
  };
  std::map<std::filesystem::path, Entry> entries_;
};

/// The parts and their digest.
struct RunFingerprint {
  std::string sha256;                                            ///< of `text`
  std::string text;                                              ///< one line per part
  std::vector<std::pair<std::string, std::string>> inputs;       ///< input file -> SHA-256
  std::map<std::string, std::string> library_sha256;             ///< stage id -> its library's SHA-256
};

RunFingerprint run_fingerprint(const ValidatedPipeline& pipeline, FileHashCache& hashes);

/// run_fingerprint on a thread of its own, at the lowest priority (SCHED_IDLE) while the
/// stages run: it gets a core only when they leave one idle (a single-threaded stage, a wait
/// for the disk), so hashing tens of MB of inputs no longer delays the first stage
/// (docs/benchmarks.md#fixed-cost). get() raises it to the normal priority before waiting,
/// so a busy machine cannot starve it. `pipeline` and `hashes` must stay untouched until
/// get() returns.
class BackgroundFingerprint {
 public:
  BackgroundFingerprint(const ValidatedPipeline& pipeline, FileHashCache& hashes);
  BackgroundFingerprint(const BackgroundFingerprint&) = delete;
  BackgroundFingerprint& operator=(const BackgroundFingerprint&) = delete;
  /// Waits for the thread when get() was not called.
  ~BackgroundFingerprint();
  /// The fingerprint (once; rethrows what run_fingerprint threw).
  RunFingerprint get();

 private:
  /// Raises the thread to the normal priority and joins it (once).
  void finish();
  std::promise<RunFingerprint> promise_;
  std::future<RunFingerprint> result_;
  std::thread thread_;
};

}  // namespace kinelab::host
