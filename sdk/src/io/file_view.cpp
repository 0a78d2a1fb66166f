#include "file_view.hpp"

#include <cerrno>
#include <cstring>

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#define KINELAB_FILE_VIEW_MMAP 1
#endif

#include "kinelab/error.hpp"
#include "kinelab/io/csv_table.hpp"

namespace kinelab::io::detail {

FileView::FileView(const std::filesystem::path& file) {
#ifdef KINELAB_FILE_VIEW_MMAP
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw DataError(file.string() + ": cannot open the file (" + std::strerror(errno) + ")");
  struct stat info {};
  if (::fstat(fd, &info) == 0 && S_ISREG(info.st_mode) && info.st_size > 0) {
    const auto bytes = static_cast<std::size_t>(info.st_size);
    int flags = MAP_PRIVATE;
#ifdef MAP_POPULATE
    flags |= MAP_POPULATE;  // map every page now, in one go, instead of one fault per page
#endif
    void* map = ::mmap(nullptr, bytes, PROT_READ, flags, fd, 0);
    if (map != MAP_FAILED) {
      ::close(fd);
      map_ = map;
      map_bytes_ = bytes;
      text_ = std::string_view(static_cast<const char*>(map), bytes);
      return;
    }
  }
  // Not mappable (a pipe, a device, an empty file): read what the open descriptor gives;
  // opening the file again could lose a pipe's data.
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n > 0) {
      copy_.append(buffer, static_cast<std::size_t>(n));
    } else if (n == 0) {
      break;
    } else if (errno != EINTR) {
      const int error = errno;
      ::close(fd);
      throw DataError(file.string() + ": read error (" + std::strerror(error) + ")");
    }
  }
  ::close(fd);
#else
  copy_ = read_text_file(file);
#endif
  text_ = copy_;
}

FileView::~FileView() {
#ifdef KINELAB_FILE_VIEW_MMAP
  if (map_) ::munmap(map_, map_bytes_);
#endif
}

}  // namespace kinelab::io::detail
