#include "kinelab/host/json_writer.hpp"

#include <charconv>
#include <cmath>

#include <kinelab/utf8_text.hpp>

namespace kinelab::host {

std::string JsonWriter::quote(std::string_view s) {
  std::string out = "\"";
  // JSON text is UTF-8 (RFC 8259): a byte that is not part of a well-formed sequence (a
  // plugin's message carrying Latin-1, a cut multi-byte name) becomes U+FFFD, so run.json
  // always parses; the stock readers refuse such names before they get here.
  while (!s.empty()) {
    const std::size_t bad = first_invalid_utf8(s);
    for (unsigned char c : s.substr(0, bad)) {
      switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        default:
          if (c < 0x20) {
            static const char* hex = "0123456789abcdef";
            out += "\\u00";
            out += hex[c >> 4];
            out += hex[c & 15];
          } else {
            out += static_cast<char>(c);
          }
      }
    }
    if (bad == std::string_view::npos) break;
    out += "\\ufffd";
    s.remove_prefix(bad + 1);
  }
  return out + "\"";
}

void JsonWriter::newline() {
  out_ += '\n';
  out_.append(2 * first_.size(), ' ');
}

void JsonWriter::before_value() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) out_ += ',';
    first_.back() = false;
    newline();
  }
}

void JsonWriter::begin_object() {
  before_value();
  out_ += '{';
  first_.push_back(true);
}

void JsonWriter::end_object() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) newline();
  out_ += '}';
  if (first_.empty()) out_ += '\n';
}

void JsonWriter::begin_array() {
  before_value();
  out_ += '[';
  first_.push_back(true);
}

void JsonWriter::end_array() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) newline();
  out_ += ']';
  if (first_.empty()) out_ += '\n';
}

void JsonWriter::key(std::string_view k) {
  before_value();
  out_ += quote(k) + ": ";
  after_key_ = true;
}

void JsonWriter::value(std::string_view s) {
  before_value();
  out_ += quote(s);
}

void JsonWriter::value(double d) {
  before_value();
  if (!std::isfinite(d)) {
    out_ += "null";  // JSON has no NaN or infinity
    return;
  }
  char buf[32];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, d);
  out_.append(buf, p);
}

void JsonWriter::value(std::int64_t i) {
  before_value();
  out_ += std::to_string(i);
}

void JsonWriter::value(bool b) {
  before_value();
  out_ += b ? "true" : "false";
}

void JsonWriter::null() {
  before_value();
  out_ += "null";
}

}  // namespace kinelab::host
