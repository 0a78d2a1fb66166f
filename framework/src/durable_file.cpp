#include "kinelab/host/durable_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include <kinelab/error.hpp>

namespace kinelab::host {
namespace {

// fsync, retried when a signal interrupts it.
int fsync_retrying(int fd) {
  int rc = 0;
  do rc = ::fsync(fd);
  while (rc != 0 && errno == EINTR);
  return rc;
}

}  // namespace

void sync_descriptor(int fd, const std::filesystem::path& file) {
  if (fsync_retrying(fd) != 0)
    throw Error("cannot flush " + file.string() + " to disk: " + std::strerror(errno));
}

void sync_file(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Error("cannot open " + file.string() + " to flush it: " + std::strerror(errno));
  const int rc = fsync_retrying(fd);
  const int error = errno;
  ::close(fd);
  if (rc != 0) throw Error("cannot flush " + file.string() + " to disk: " + std::strerror(error));
}

void sync_folder(const std::filesystem::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw Error("cannot open the folder " + dir.string() + " to flush it: " + std::strerror(errno));
  const int rc = fsync_retrying(fd);
  const int error = errno;
  ::close(fd);
  if (rc != 0 && error != EINVAL)
    throw Error("cannot flush the folder " + dir.string() + " to disk: " + std::strerror(error));
}

}  // namespace kinelab::host
