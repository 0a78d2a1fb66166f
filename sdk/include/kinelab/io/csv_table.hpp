#pragma once
/// \file
/// Fast numeric CSV reading: header rows of names, then rows of numbers.
///
/// The reader takes the whole file in one read and parses it in place with
/// std::from_chars (no allocation per cell); a 1 M-row file of 60 columns parses in well
/// under a second. Rules:
/// - Cells are separated by `delimiter` (',' by default); a line ends at LF or CRLF; a
///   UTF-8 byte-order mark at the start is skipped. Completely empty lines are skipped.
/// - Header cells may be quoted ("a,b" with "" for a quote) and are trimmed of spaces.
/// - A data cell that is empty (or only spaces) or reads `NaN`/`nan` is missing: NaN.
///   A leading '+' is accepted. `inf` and anything that is not a number are errors.
/// - Columns listed in `CsvReadOptions::text_columns` keep their cells as text (their
///   numeric value is NaN), e.g. the `name` column of a control-point file.
/// - Every data row must have as many cells as the (last) header row.
/// - With `threads` > 1 a large file is cut at line ends into parts parsed side by side;
///   the result, and the first error reported, are the same as with one thread.
/// Errors are kinelab::DataError with the file name and 1-based line number,
/// e.g. "left.csv:17: 5 cells, but the header has 7 columns".

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kinelab/io/uninitialized_allocator.hpp"
#include "kinelab/sdk_export.hpp"

namespace kinelab::io {

/// How to read a CSV file.
struct CsvReadOptions {
  std::size_t header_rows = 1;            ///< rows of names before the data (DeepLabCut: 3 or 4)
  char delimiter = ',';                   ///< cell separator
  std::vector<std::size_t> text_columns;  ///< 0-based columns whose cells are kept as text
  unsigned threads = 1;                   ///< parse with up to this many threads (files over 1 MiB per thread)
};

/// A CSV file read into memory: header rows and a row-major matrix of numbers.
struct KINELAB_SDK_EXPORT CsvTable {
  std::string source;                             ///< file name used in messages
  std::vector<std::vector<std::string>> headers;  ///< header rows (the last one names the columns)
  std::size_t rows = 0;                           ///< number of data rows
  std::size_t columns = 0;                        ///< number of columns
  /// rows × columns, row-major, NaN = missing (the parser writes every value, so the
  /// storage is not zeroed first).
  std::vector<double, UninitializedAllocator<double>> values;
  std::vector<std::size_t> line_numbers;          ///< 1-based file line of each data row
  std::vector<std::size_t> text_columns;          ///< as in CsvReadOptions, sorted
  std::vector<std::string> text;                  ///< rows × text_columns.size(), row-major

  /// Column names: the last header row (empty when header_rows was 0).
  const std::vector<std::string>& names() const;
  /// Value of `row`, `column` (NaN = missing).
  double at(std::size_t row, std::size_t column) const { return values[row * columns + column]; }
  /// Pointer to the first value of `row` (`columns` values follow).
  const double* row_data(std::size_t row) const { return values.data() + row * columns; }
  /// Text of a text column (`column` must be one of text_columns).
  const std::string& text_at(std::size_t row, std::size_t column) const;
  /// Index of the column named `name` in the last header row, or nothing.
  std::optional<std::size_t> column(std::string_view name) const;
  /// "source:line" of data row `row`, the prefix of a DataError message.
  std::string where(std::size_t row) const;
};

/// Reads and parses `file`. The file name (as given) names the file in messages.
/// Throws DataError when the file cannot be read or is malformed.
KINELAB_SDK_EXPORT CsvTable read_csv(const std::filesystem::path& file, const CsvReadOptions& options = {});

/// Parses CSV `text`; `source` names it in messages. Throws DataError when malformed.
KINELAB_SDK_EXPORT CsvTable parse_csv(std::string_view text, std::string source,
                                      const CsvReadOptions& options = {});

/// Reads a whole file into a string (one read). Throws DataError when it cannot.
KINELAB_SDK_EXPORT std::string read_text_file(const std::filesystem::path& file);

}  // namespace kinelab::io
