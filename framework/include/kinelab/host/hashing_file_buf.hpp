#pragma once
/// \file
/// A stream buffer that writes a new file and computes its SHA-256 from the bytes as they
/// pass, so an artifact is hashed while it is written instead of being read back afterwards.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <streambuf>
#include <string>
#include <vector>

#include "kinelab/host/sha256.hpp"
#include "kinelab/host/background_flusher.hpp"

namespace kinelab::host {

/// Writes to a file it creates (or truncates) with POSIX write(2), through a 256 KiB buffer;
/// a write larger than the buffer goes to the file directly. A thread makes what is written
/// durable every 4 MiB (BackgroundFlusher), so close()'s fsync waits for less. Seeking is supported, but the
/// running hash then no longer describes the file: sha256() gives nothing and the caller
/// hashes the file itself.
class HashingFileBuf final : public std::streambuf {
 public:
  /// Creates `file` (mode 0666 less the umask). Check is_open().
  explicit HashingFileBuf(const std::filesystem::path& file);
  HashingFileBuf(const HashingFileBuf&) = delete;
  HashingFileBuf& operator=(const HashingFileBuf&) = delete;
  /// Closes the file if close() was not called (errors are then lost).
  ~HashingFileBuf() override;

  /// True when the file was created.
  bool is_open() const { return fd_ >= 0; }
  /// Writes what is buffered, flushes the file to disk (fsync; not with `flush_to_disk`
  /// false: the caller fsyncs it later, OutputFolder's groups) and closes it; false when a
  /// write, the fsync or the close failed.
  bool close(bool flush_to_disk = true);
  /// Lower-case hex SHA-256 of everything written, once closed without error and without
  /// a seek; otherwise nothing.
  std::optional<std::string> sha256() const { return digest_; }
  /// Bytes from the file's start made durable by the background flushes so far.
  std::int64_t background_durable_bytes() const { return flusher_ ? flusher_->durable_bytes() : 0; }

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;
  int sync() override;
  pos_type seekoff(off_type off, std::ios_base::seekdir dir, std::ios_base::openmode which) override;
  pos_type seekpos(pos_type pos, std::ios_base::openmode which) override;

 private:
  /// Hashes and writes [data, data + size) at the file position; false on an error.
  bool write_through(const char* data, std::size_t size);
  bool flush_buffer();

  int fd_ = -1;
  std::int64_t file_pos_ = 0;  // file offset of the buffer's first byte
  bool failed_ = false;
  bool seeked_ = false;
  std::vector<char> buffer_;
  Sha256 hash_;
  std::unique_ptr<BackgroundFlusher> flusher_;  // set when the file is open
  std::optional<std::string> digest_;
};

}  // namespace kinelab::host
