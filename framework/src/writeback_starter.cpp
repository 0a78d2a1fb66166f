#include "kinelab/host/writeback_starter.hpp"

#include <fcntl.h>

namespace kinelab::host {

void WritebackStarter::written_up_to(std::int64_t end) {
  if (fd_ < 0 || chunk_ == 0) return;
  const auto chunk = static_cast<std::int64_t>(chunk_);
  const std::int64_t whole = end / chunk * chunk;
  if (whole <= started_) return;
  // Asynchronous: queues the dirty pages for writing and returns; it does not wait for
  // them (SYNC_FILE_RANGE_WAIT_* are not given).
  if (::sync_file_range(fd_, started_, whole - started_, SYNC_FILE_RANGE_WRITE) != 0) {
    fd_ = -1;
    return;
  }
  started_ = whole;
}

}  // namespace kinelab::host
