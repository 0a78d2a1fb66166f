#pragma once
/// \file
/// The run's output folder: every file is written atomically (temporary file in the same
/// folder, fsync, then rename; the folder is fsynced once for all the renames before the run
/// records them, see sync_folders: a finished file is on disk before it counts as written),
/// names cannot leave the folder, and inputs are never overwritten.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <future>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "kinelab/host/pending_temp_files.hpp"

namespace kinelab::host {

/// A file the run wrote.
struct ArtifactRecord {
  std::filesystem::path path;   ///< relative to the output folder
  std::string stage;            ///< stage id ("" for run.json itself)
  std::string description;
  std::uintmax_t bytes = 0;
  std::string sha256;
};

/// The output folder of one run.
/// Temporary files are named ".<final name>.tmp-<pid>-<n>". One that a writer leaves (it
/// threw) is removed at once; one an abruptly ended run left is removed by the next
/// OutputFolder on that folder (when process <pid> no longer exists).
class OutputFolder {
 public:
  /// Creates `dir` (and parents) and removes the stale temporary files in it. `inputs` are
  /// files the run reads: writing over any of them is refused. Throws kinelab::Error when
  /// the folder cannot be made.
  OutputFolder(std::filesystem::path dir, std::vector<std::filesystem::path> inputs);
  /// Flushes the folders still holding unflushed renames (best effort; see sync_folders).
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  /// The run's input files, their symbolic links resolved (as given to the constructor).
  const std::vector<std::filesystem::path>& inputs() const { return inputs_; }
  /// The stale temporary files the constructor removed, relative to dir().
  const std::vector<std::filesystem::path>& stale_temp_files_removed() const { return stale_removed_; }

  /// Writes `relative_name` atomically with `write` filling a stream; returns the final path.
  std::filesystem::path write(const std::string& relative_name, const std::string& stage,
                              const std::string& description, const std::function<void(std::ostream&)>& write);
  /// Writes `relative_name` atomically with `write` given a temporary path to fill.
  std::filesystem::path write_file(const std::string& relative_name, const std::string& stage,
                                   const std::string& description,
                                   const std::function<void(const std::filesystem::path&)>& write);
  /// Opens a group (a stage's files, the run's last files): until end_group(), write() and
  /// write_file() leave each finished file under its temporary name, not yet flushed, and
  /// return the path it will have. One fsync per file costs a disk cache flush each
  /// (milliseconds even for a small file); the group's are issued at once and share them.
  void begin_group();
  /// Flushes every file of the group to disk (their fsyncs in parallel), then renames each
  /// into place in the order written and records it, as write() does outside a group.
  /// Throws kinelab::Error with the first failure after committing every file it could (a
  /// file that could not be flushed is removed, never renamed).
  void end_group();
  /// `flushed` ends when a file the run wrote into the folder first (run.json's "running"
  /// record, written by replace_file) is on disk; no file is renamed into the folder, and
  /// sync_folders does not return, before it has ended (its error is thrown instead), so
  /// the record's flushes overlap the first stages' work.
  void flush_before_renames(std::shared_future<void> flushed);
  /// Flushes (fsync) every folder a file was renamed into since the last call, each once, so
  /// the names of every file written so far are on disk. Each file's bytes were flushed
  /// before its rename. Call it before a record lists the files as written (run.json);
  /// throws kinelab::Error when a folder cannot be flushed.
  void sync_folders();
  /// Every artifact written so far, in order.
  std::vector<ArtifactRecord> artifacts() const;

 private:
  std::filesystem::path target_for(const std::string& relative_name) const;
  /// The folder of `rel` inside dir_, its symbolic links resolved (ec set when that fails).
  std::filesystem::path folder_inside(const std::filesystem::path& rel, std::error_code& ec) const;
  void sweep_stale_temp_files();
  /// A finished temporary file and where it goes.
  struct Finished {
    std::filesystem::path temp;
    std::filesystem::path target;
    std::string stage;
    std::string description;
    std::optional<std::string> sha256;  ///< none: hash the file when it is committed
    std::unique_ptr<PendingTempFile> guard;
  };
  /// Lets `writer` fill a temporary file beside the target (removing it when `writer`
  /// throws; `flush` tells it whether to fsync the file itself: not inside a group).
  Finished write_temp(const std::string& relative_name,
                      const std::function<void(const std::filesystem::path&, bool flush)>& writer);
  /// Renames a flushed file into place and records it; inside a group, keeps it for end_group().
  std::filesystem::path commit(Finished f);
  bool grouping() const;
  void wait_before_renaming() const;
  /// Records the artifact `target` (its bytes and `sha256`); returns `target`.
  std::filesystem::path record(const std::filesystem::path& target, const std::string& stage,
                               const std::string& description, std::string sha256);
  std::filesystem::path dir_;
  std::vector<std::filesystem::path> inputs_;
  std::vector<std::filesystem::path> stale_removed_;
  mutable std::mutex mutex_;
  std::vector<ArtifactRecord> artifacts_;
  std::set<std::filesystem::path> unsynced_folders_;  ///< renamed into, not yet fsynced
  std::shared_future<void> before_renames_;
  bool grouping_ = false;
  std::vector<Finished> group_;  ///< written in the open group, not yet flushed nor renamed
};

/// Writes `text` to `file` atomically and durably (temporary file beside it, fsync, rename,
/// fsync of the folder). `before_rename`, when given, runs on a thread while the temporary
/// file is flushed, and both must succeed before the rename (run.json: the output folder's
/// sync_folders, so the files it lists are named on disk before it is); otherwise the
/// temporary file is removed and the first error thrown.
void write_file_atomically(const std::filesystem::path& file, const std::string& text,
                           const std::function<void()>& before_rename = {});
/// Replaces `file` by `text` atomically (temporary file beside it, rename) but not durably:
/// the caller flushes the file and its folder (sync_file, sync_folder) before it relies on it.
void replace_file(const std::filesystem::path& file, const std::string& text);

}  // namespace kinelab::host
