#pragma once
/// \file
/// Starting the kernel's writeback of a file while it is still being written: every
/// `chunk` bytes, sync_file_range(SYNC_FILE_RANGE_WRITE) queues what was written since, so
/// the disk writes the first megabytes while the rest is formatted and the fsync before the
/// file's rename waits only for the tail (docs/benchmarks.md#fixed-cost). It makes nothing
/// durable by itself: the fsync still does that.

#include <cstddef>
#include <cstdint>

namespace kinelab::host {

/// Follows one file descriptor's sequential writes and starts their writeback chunk by chunk.
class WritebackStarter {
 public:
  static constexpr std::size_t kDefaultChunkBytes = std::size_t{8} << 20;

  /// `fd`: the file being written; `chunk_bytes`: how much to gather before one start.
  explicit WritebackStarter(int fd = -1, std::size_t chunk_bytes = kDefaultChunkBytes)
      : fd_(fd), chunk_(chunk_bytes) {}

  /// The file's bytes [0, end) are written: starts the writeback of the whole chunks not
  /// started yet. After a failure (a file system without sync_file_range, a pipe) it stops
  /// trying; the fsync at the end is unaffected.
  void written_up_to(std::int64_t end);
  /// Stops starting writeback (the writes are no longer sequential: a seek).
  void stop() { fd_ = -1; }

  /// Bytes from the start of the file whose writeback was started.
  std::int64_t started_bytes() const { return started_; }

 private:
  int fd_;
  std::size_t chunk_;
  std::int64_t started_ = 0;
};

}  // namespace kinelab::host
