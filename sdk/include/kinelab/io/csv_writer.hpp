#pragma once
/// \file
/// Fast CSV writing: numbers formatted with std::to_chars in the shortest form that reads
/// back to the same double (so a written file round-trips exactly), buffered output.
/// Missing values (NaN) are written as empty cells.

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "kinelab/toolkit_export.hpp"

namespace kinelab::io {

/// Appends `value` in the shortest decimal form that parses back to the same double
/// (std::to_chars); NaN appends nothing (an empty cell), ±inf appends "inf"/"-inf".
KINELAB_TOOLKIT_EXPORT void append_number(std::string& out, double value);
/// Appends `value` rounded to `decimals` digits after the point ("1.250000" for 1.25 and 6);
/// nothing for NaN. Faster than the shortest form and shorter for fixed-precision data;
/// exact to half a unit of the last digit. Values too large for that (|value|·10^decimals
/// ≥ 2^53) fall back to the shortest round-trip form.
KINELAB_TOOLKIT_EXPORT void append_fixed(std::string& out, double value, int decimals);
/// Appends a whole number.
KINELAB_TOOLKIT_EXPORT void append_number(std::string& out, std::int64_t value);
/// Appends `text` as one CSV cell, quoted (with "" for a quote) when it holds the
/// delimiter, a quote, a line break or leading/trailing spaces.
KINELAB_TOOLKIT_EXPORT void append_cell_text(std::string& out, std::string_view text, char delimiter = ',');

/// Writes CSV rows to a stream through a buffer. Cells are separated automatically:
/// call cell() for each cell of a row, then end_row(). Call finish() at the end (the
/// destructor does not write, so a failing stream cannot throw from it).
class KINELAB_TOOLKIT_EXPORT CsvWriter {
 public:
  /// Writes to `out`, flushing every `buffer_bytes` (default 1 MiB).
  explicit CsvWriter(std::ostream& out, char delimiter = ',', std::size_t buffer_bytes = std::size_t{1} << 20);
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  ~CsvWriter();

  /// Writes a whole row of text cells (a header) and ends it.
  void header(const std::vector<std::string>& names);
  /// A number cell (NaN: empty cell).
  void cell(double value);
  /// A whole-number cell.
  void cell(std::int64_t value);
  /// A text cell (quoted when needed).
  void cell(std::string_view text);
  /// An empty cell.
  void empty_cell();
  /// Ends the current row.
  void end_row();
  /// Writes the buffer to the stream; throws kinelab::Error when the stream fails.
  void flush();
  /// Flushes; call once after the last row.
  void finish();

 private:
  struct Impl;                  // the stream, the buffer and the row state
  std::unique_ptr<Impl> impl_;  // pimpl: the layout can change without breaking plugins
};

}  // namespace kinelab::io
