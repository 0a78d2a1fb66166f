#include "kinelab/io/csv_writer.hpp"

#include <array>
#include <charconv>
#include <cstring>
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

namespace {
// "00" "01" ... "99": the digits of 0..99, two at a time.
constexpr auto kDigitPairsArray = [] {
  std::array<char, 200> a{};
  for (int i = 0; i < 100; ++i) {
    a[2 * i] = static_cast<char>('0' + i / 10);
    a[2 * i + 1] = static_cast<char>('0' + i % 10);
  }
  return a;
}();
const char* const kDigitPairs = kDigitPairsArray.data();
}  // namespace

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
  // Integer arithmetic: the digits of round(value * 10^d), written right to left into a
  // local buffer with the point put back in, then appended once.
  const bool negative = scaled < 0;
  auto units = static_cast<std::uint64_t>(negative ? -scaled : scaled);
  char buf[40];
  char* end = buf + sizeof buf;
  char* p = end;
  int k = 0;
  for (; k + 2 <= decimals; k += 2) {  // two digits per division
    p -= 2;
    std::memcpy(p, kDigitPairs + 2 * (units % 100), 2);
    units /= 100;
  }
  if (k < decimals) {
    *--p = static_cast<char>('0' + units % 10);
    units /= 10;
  }
  if (decimals > 0) *--p = '.';
  while (units >= 10) {
    p -= 2;
    std::memcpy(p, kDigitPairs + 2 * (units % 100), 2);
    units /= 100;
  }
  if (units > 0 || *p == '.' || p == end) *--p = static_cast<char>('0' + units);
  if (negative) *--p = '-';
  out.append(p, static_cast<std::size_t>(end - p));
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
