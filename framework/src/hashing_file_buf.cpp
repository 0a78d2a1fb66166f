#include "kinelab/host/hashing_file_buf.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

namespace kinelab::host {
namespace {

constexpr std::size_t kBufferBytes = std::size_t{256} << 10;

}  // namespace

HashingFileBuf::HashingFileBuf(const std::filesystem::path& file) : buffer_(kBufferBytes) {
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0666);
  if (fd_ >= 0) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    flusher_ = std::make_unique<BackgroundFlusher>(fd_);
  }
}

HashingFileBuf::~HashingFileBuf() {
  if (fd_ >= 0) close();
}

bool HashingFileBuf::write_through(const char* data, std::size_t size) {
  if (failed_) return false;
  if (!seeked_) hash_.update(data, size);
  while (size > 0) {
    const ssize_t n = ::write(fd_, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      failed_ = true;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
    file_pos_ += n;
  }
  flusher_->written_up_to(file_pos_);
  return true;
}

bool HashingFileBuf::flush_buffer() {
  const auto pending = static_cast<std::size_t>(pptr() - pbase());
  setp(buffer_.data(), buffer_.data() + buffer_.size());
  return pending == 0 || write_through(buffer_.data(), pending);
}

HashingFileBuf::int_type HashingFileBuf::overflow(int_type c) {
  if (fd_ < 0 || !flush_buffer()) return traits_type::eof();
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  return traits_type::not_eof(c);
}

std::streamsize HashingFileBuf::xsputn(const char* s, std::streamsize n) {
  if (fd_ < 0 || n <= 0) return 0;
  const auto size = static_cast<std::size_t>(n);
  if (size <= static_cast<std::size_t>(epptr() - pptr())) {  // fits: buffer it
    traits_type::copy(pptr(), s, size);
    pbump(static_cast<int>(size));
    return n;
  }
  // Too large for what is left: what is buffered, then the data itself, without a copy.
  if (!flush_buffer()) return 0;
  if (size < buffer_.size() / 2) {
    traits_type::copy(pptr(), s, size);
    pbump(static_cast<int>(size));
    return n;
  }
  return write_through(s, size) ? n : 0;
}

int HashingFileBuf::sync() { return fd_ >= 0 && flush_buffer() ? 0 : -1; }

HashingFileBuf::pos_type HashingFileBuf::seekoff(off_type off, std::ios_base::seekdir dir,
                                                 std::ios_base::openmode which) {
  if (fd_ < 0 || !(which & std::ios_base::out)) return pos_type(off_type(-1));
  if (off == 0 && dir == std::ios_base::cur)  // tellp(): where the next byte goes
    return pos_type(file_pos_ + (pptr() - pbase()));
  if (!flush_buffer()) return pos_type(off_type(-1));
  const int whence = dir == std::ios_base::beg ? SEEK_SET : dir == std::ios_base::cur ? SEEK_CUR : SEEK_END;
  const off_t at = ::lseek(fd_, static_cast<off_t>(off), whence);
  if (at < 0) return pos_type(off_type(-1));
  seeked_ = true;  // the bytes are no longer hashed in file order
  flusher_->stop();
  file_pos_ = at;
  return pos_type(off_type(at));
}

HashingFileBuf::pos_type HashingFileBuf::seekpos(pos_type pos, std::ios_base::openmode which) {
  return seekoff(off_type(pos), std::ios_base::beg, which);
}

bool HashingFileBuf::close(bool flush_to_disk) {
  if (fd_ < 0) return false;
  const bool flushed = flush_buffer();
  // Before the fsync and the close: the thread's fdatasync uses the descriptor, and an I/O
  // error it saw is not reported again to the fsync below.
  const bool background_ok = flusher_->finish();
  // The bytes reach the disk before the file counts as written (it is renamed into place next).
  int synced = 0;
  if (flush_to_disk) {
    do synced = ::fsync(fd_);
    while (synced != 0 && errno == EINTR);
  }
  const bool closed = ::close(fd_) == 0;
  fd_ = -1;
  setp(nullptr, nullptr);
  if (!flushed || !background_ok || synced != 0 || !closed) failed_ = true;
  if (!failed_ && !seeked_) digest_ = hash_.hex();
  return !failed_;
}

}  // namespace kinelab::host
