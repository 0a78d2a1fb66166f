#pragma once
// A comma-separated table read whole: a header row and rows of cells (tests only).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace kinelab::test {

/// A CSV file: its header (when asked for) and its rows, cells as text.
class CsvTable {
 public:
  /// Reads `file`; when `has_header`, the first row becomes header(). Throws std::runtime_error
  /// naming the file and line when it cannot be read or a row has a different cell count.
  static CsvTable read(const std::filesystem::path& file, bool has_header = true);

  /// Column names (empty when read without a header).
  const std::vector<std::string>& header() const { return header_; }
  /// Data rows.
  const std::vector<std::vector<std::string>>& rows() const { return rows_; }
  /// Index of a header column; throws std::runtime_error when it is absent.
  std::size_t column(const std::string& name) const;
  /// Cell (row, col) as a number: NaN for an empty cell; throws on text that is not a number.
  double number(std::size_t row, std::size_t col) const;

 private:
  std::filesystem::path file_;
  std::size_t first_data_line_ = 2;  // line number of rows_[0] in the file
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace kinelab::test
