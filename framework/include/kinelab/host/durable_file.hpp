#pragma once
/// \file
/// Making a finished file durable: its bytes and its name reach the disk before the run
/// counts it as written (fsync of the file, then of the folder that holds its name).

#include <filesystem>

namespace kinelab::host {

/// fsync(2) of the open descriptor `fd`; throws kinelab::Error naming `file` when it fails.
void sync_descriptor(int fd, const std::filesystem::path& file);
/// Opens `file` and fsyncs it; throws kinelab::Error when that fails.
void sync_file(const std::filesystem::path& file);
/// fsyncs the folder `dir`, so a rename or a new name in it is on disk; throws
/// kinelab::Error when that fails (a file system that cannot sync folders, EINVAL, is
/// accepted: it has nothing to sync).
void sync_folder(const std::filesystem::path& dir);

}  // namespace kinelab::host
