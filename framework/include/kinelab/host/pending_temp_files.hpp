#pragma once
/// \file
/// The temporary files being written right now, in a fixed table a signal handler can read:
/// an abrupt end (a second Ctrl-C) unlinks them so no partial file stays behind. Temporary
/// names never look like final names (".<name>.tmp-<pid>-<n>"), and a file reaches its
/// final name only by rename, so a partial file is never left under a final name.

#include <filesystem>

namespace kinelab::host {

/// Registers `temp` for the lifetime of the object (when the table is full, the file is
/// not registered and only the regular clean-up of OutputFolder applies).
class PendingTempFile {
 public:
  explicit PendingTempFile(const std::filesystem::path& temp);
  ~PendingTempFile();
  PendingTempFile(const PendingTempFile&) = delete;
  PendingTempFile& operator=(const PendingTempFile&) = delete;

 private:
  int slot_ = -1;
};

/// Unlinks every registered temporary file. Async-signal-safe (only unlink(2) and atomics).
void unlink_pending_temp_files() noexcept;

}  // namespace kinelab::host
