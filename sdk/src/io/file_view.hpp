#pragma once
// A read-only view of a whole file's bytes: the file mapped into memory when it is a
// regular file (no copy; the pages come straight from the page cache), else read into a
// string (pipes, empty files; read_text_file on systems without mmap). For read_csv.

#include <filesystem>
#include <string>
#include <string_view>

namespace kinelab::io::detail {

/// The bytes of a file, for as long as the object lives. A mapped file must not be
/// truncated by another process while it is viewed (reading the lost pages would fault).
class FileView {
 public:
  /// Opens `file`; throws DataError "<file>: cannot open the file (<reason>)" or
  /// "<file>: read error (<reason>)", the messages of read_text_file.
  explicit FileView(const std::filesystem::path& file);
  FileView(const FileView&) = delete;
  FileView& operator=(const FileView&) = delete;
  ~FileView();

  /// The file's bytes.
  std::string_view text() const { return text_; }

 private:
  std::string_view text_;
  void* map_ = nullptr;  // the mapping, when there is one
  std::size_t map_bytes_ = 0;
  std::string copy_;     // the bytes read, when the file is not mapped
};

}  // namespace kinelab::io::detail
