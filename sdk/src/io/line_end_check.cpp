#include "kinelab/io/line_end_check.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace kinelab::io {

std::optional<std::string> unterminated_last_line(const std::filesystem::path& file, const std::string& where) {
  // One byte at the end, read with pread: the file was read whole a moment ago, so this costs
  // a system call, not a second read of the file.
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  struct stat st {};
  char last = '\n';
  const bool read_it = ::fstat(fd, &st) == 0 && st.st_size > 0 && ::pread(fd, &last, 1, st.st_size - 1) == 1;
  ::close(fd);
  if (!read_it || last == '\n') return std::nullopt;
  return where + ": the last line has no line end: a file cut short while it was written ends like this, so check that "
         "its last row is complete (it was read as it stands)";
}

}  // namespace kinelab::io
