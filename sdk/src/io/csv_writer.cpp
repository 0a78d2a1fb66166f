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

void append_fixed(std::string& out, double value, int decimals) {
  if (std::isnan(value)) return;
  static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9,
                                      1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  if (decimals < 0 || decimals > 15) throw Error("append_fixed: decimals must be 0..15");
  const double scaled = std::round(value * kPow10[decimals]);
  if (!(std::abs(scaled) < 9007199254740992.0)) {  // 2^53: beyond it integers are not exact
    append_number(out, value);
    return;
  }
  // Integer arithmetic: the digits of round(value * 10^d), with the point put back in.
  auto units = static_cast<std::int64_t>(scaled);
  if (units < 0) {
    out.push_back('-');
    units = -units;
  }
  char digits[24];
  auto [end, ec] = std::to_chars(digits, digits + sizeof digits, units);
  const auto n = static_cast<int>(end - digits);
  if (n <= decimals) {
    out.append("0.");
    out.append(static_cast<std::size_t>(decimals - n), '0');
    out.append(digits, end);
    return;
  }
  out.append(digits, static_cast<std::size_t>(n - decimals));
  if (decimals > 0) {
    out.push_back('.');
    out.append(digits + (n - decimals), end);
  }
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
