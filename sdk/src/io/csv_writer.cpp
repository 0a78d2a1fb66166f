#include "kinelab/io/csv_writer.hpp"

#include <charconv>
#include <cmath>
#include <ostream>

#include "kinelab/error.hpp"

namespace kinelab::io {

void append_number(std::string& out, double value) {
  if (std::isnan(value)) return;
  char buffer[32];  // the shortest round-trip form of a double needs at most 24 chars
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec != std::errc()) throw Error("append_number: std::to_chars failed");
  out.append(buffer, ptr);
}

void append_number(std::string& out, std::int64_t value) {
  char buffer[24];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec != std::errc()) throw Error("append_number: std::to_chars failed");
  out.append(buffer, ptr);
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
