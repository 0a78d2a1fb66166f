#pragma once
/// \file
/// Making a file durable chunk by chunk while it is still being written. On virtual disks
/// the cost of an fsync is mostly the device's cache flush, and it grows with what was
/// written since the last one: one fsync of 60 MB at the end waited 30 ms, the same file
/// flushed by a thread every 4 MiB while it was written left 0.1-3 ms for the last fsync
/// (docs/benchmarks.md#durable-writes). Starting the writeback alone (sync_file_range
/// SYNC_FILE_RANGE_WRITE, the previous approach) left the flush for the end.

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <thread>

namespace kinelab::host {

/// Follows one file descriptor's sequential writes; each time another `chunk` bytes are
/// written, a thread of its own calls fdatasync(2) on the descriptor (one request at a time;
/// requests made while one runs are merged). The caller still fsyncs at the end: that is what
/// makes the file durable, and it then has little left to wait for.
class BackgroundFlusher {
 public:
  static constexpr std::size_t kDefaultChunkBytes = std::size_t{4} << 20;

  /// `fd`: the file being written (it must stay open until finish()); `chunk_bytes`: how
  /// much is written between two requests.
  explicit BackgroundFlusher(int fd, std::size_t chunk_bytes = kDefaultChunkBytes);
  BackgroundFlusher(const BackgroundFlusher&) = delete;
  BackgroundFlusher& operator=(const BackgroundFlusher&) = delete;
  /// finish(), its result unused.
  ~BackgroundFlusher();

  /// The file's bytes [0, end) are written: asks for a flush when a whole chunk more is
  /// written than was last asked for. The thread starts with the first request.
  void written_up_to(std::int64_t end);
  /// No further requests (the writes are no longer sequential: a seek); a flush under way
  /// still completes.
  void stop();
  /// Waits for the flush under way (a request not yet taken up is dropped: the caller's
  /// fsync comes next) and ends the thread. False when a background fdatasync
  /// failed with an I/O error: the kernel reports a writeback error to one fsync of a
  /// descriptor only, so the caller must treat the file as not written. A descriptor that
  /// cannot be flushed (a pipe: EINVAL) only ends the requests.
  bool finish();

  /// Bytes from the file's start that a background fdatasync has made durable so far.
  std::int64_t durable_bytes() const;

 private:
  void run();

  const int fd_;
  const std::int64_t chunk_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::thread thread_;
  std::int64_t requested_ = 0;  // [0, requested_) asked to be durable
  std::int64_t durable_ = 0;    // [0, durable_) made durable
  bool stopped_ = false;        // no more requests
  bool ending_ = false;         // finish(): the thread ends once idle
  bool failed_ = false;         // an fdatasync reported an I/O error
};

}  // namespace kinelab::host
