#include "kinelab/host/background_flusher.hpp"

#include <unistd.h>

#include <cerrno>

namespace kinelab::host {

BackgroundFlusher::BackgroundFlusher(int fd, std::size_t chunk_bytes)
    : fd_(fd), chunk_(static_cast<std::int64_t>(chunk_bytes)) {
  if (fd_ < 0 || chunk_ <= 0) stopped_ = true;
}

BackgroundFlusher::~BackgroundFlusher() { finish(); }

void BackgroundFlusher::written_up_to(std::int64_t end) {
  std::lock_guard lock(mutex_);
  if (stopped_ || end - requested_ < chunk_) return;
  requested_ = end;
  if (!thread_.joinable()) thread_ = std::thread([this] { run(); });
  wake_.notify_one();
}

void BackgroundFlusher::stop() {
  std::lock_guard lock(mutex_);
  stopped_ = true;
}

bool BackgroundFlusher::finish() {
  {
    std::lock_guard lock(mutex_);
    stopped_ = ending_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(mutex_);
  return !failed_;
}

std::int64_t BackgroundFlusher::durable_bytes() const {
  std::lock_guard lock(mutex_);
  return durable_;
}

void BackgroundFlusher::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return ending_ || requested_ > durable_; });
    // At finish() the caller's own fsync comes next and covers what is still asked.
    if (ending_ || failed_) return;
    const std::int64_t target = requested_;
    lock.unlock();
    int rc = 0;
    do rc = ::fdatasync(fd_);
    while (rc != 0 && errno == EINTR);
    const int error = rc == 0 ? 0 : errno;
    lock.lock();
    if (rc == 0) {
      durable_ = target;
    } else {
      stopped_ = true;
      if (error != EINVAL && error != EROFS) failed_ = true;  // EINVAL: cannot be flushed at all
      return;
    }
  }
}

}  // namespace kinelab::host
