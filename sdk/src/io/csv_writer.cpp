#include "kinelab/io/csv_writer.hpp"

#include <cmath>
#include <ostream>

#include "kinelab/error.hpp"
#include "number_text.hpp"

namespace kinelab::io {

void append_number(std::string& out, double value) {
  char buffer[detail::kNumberRoom];
  out.append(buffer, detail::put_number(buffer, value));
}

void append_fixed(std::string& out, double value, int decimals) {
  if (std::isnan(value)) return;
  if (decimals < 0 || decimals > 15) throw Error("append_fixed: decimals must be 0..15");
  char buffer[detail::kNumberRoom];
  out.append(buffer, detail::put_fixed(buffer, value, decimals));
}

void append_number(std::string& out, std::int64_t value) {
  char buffer[detail::kNumberRoom];
  out.append(buffer, detail::put_integer(buffer, value));
}

void append_cell_text(std::string& out, std::string_view text, char delimiter) {
  bool quote = !text.empty() && (text.front() == ' ' || text.back() == ' ' || text.front() == '\t' ||
                                 text.back() == '\t');
  for (char c : text)
    if (c == delimiter || c == '"' || c == '\n' || c == '\r') quote = true;
  if (!quote) {
    out.append(text);
    return;
  }
  out.push_back('"');
  for (char c : text) {
    if (c == '"') out.push_back('"');
    out.push_back(c);
  }
  out.push_back('"');
}

CsvWriter::CsvWriter(std::ostream& out, char delimiter, std::size_t buffer_bytes)
    : out_(out), delimiter_(delimiter), buffer_bytes_(buffer_bytes) {
  buffer_.reserve(buffer_bytes_ + 4096);
}

CsvWriter::~CsvWriter() = default;

void CsvWriter::header(const std::vector<std::string>& names) {
  for (const auto& n : names) cell(std::string_view(n));
  end_row();
}

void CsvWriter::flush() {
  if (!buffer_.empty()) {
    out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    buffer_.clear();
  }
  if (!out_) throw Error("CSV output failed (disk full or the file could not be written)");
}

}  // namespace kinelab::io
