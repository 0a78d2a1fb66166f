#include "kinelab/io/csv_writer.hpp"

#include <cmath>
#include <memory>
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

/// The writer's stream, buffer and row state.
struct CsvWriter::Impl {
  Impl(std::ostream& o, char d, std::size_t bytes) : out(o), delimiter(d), buffer_bytes(bytes) {
    buffer.reserve(buffer_bytes + 4096);
  }
  /// The delimiter before every cell but a row's first.
  void separate() {
    if (!first_in_row) buffer.push_back(delimiter);
    first_in_row = false;
  }

  std::ostream& out;
  char delimiter;
  std::size_t buffer_bytes;
  std::string buffer;
  bool first_in_row = true;
};

CsvWriter::CsvWriter(std::ostream& out, char delimiter, std::size_t buffer_bytes)
    : impl_(std::make_unique<Impl>(out, delimiter, buffer_bytes)) {}

CsvWriter::~CsvWriter() = default;

void CsvWriter::header(const std::vector<std::string>& names) {
  for (const auto& n : names) cell(std::string_view(n));
  end_row();
}

void CsvWriter::cell(double value) {
  impl_->separate();
  append_number(impl_->buffer, value);
}

void CsvWriter::cell(std::int64_t value) {
  impl_->separate();
  append_number(impl_->buffer, value);
}

void CsvWriter::cell(std::string_view text) {
  impl_->separate();
  append_cell_text(impl_->buffer, text, impl_->delimiter);
}

void CsvWriter::empty_cell() { impl_->separate(); }

void CsvWriter::end_row() {
  impl_->buffer.push_back('\n');
  impl_->first_in_row = true;
  if (impl_->buffer.size() >= impl_->buffer_bytes) flush();
}

void CsvWriter::flush() {
  auto& w = *impl_;
  if (!w.buffer.empty()) {
    w.out.write(w.buffer.data(), static_cast<std::streamsize>(w.buffer.size()));
    w.buffer.clear();
  }
  if (!w.out) throw Error("CSV output failed (disk full or the file could not be written)");
}

void CsvWriter::finish() { flush(); }

}  // namespace kinelab::io
