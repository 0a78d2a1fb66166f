#pragma once
/// \file
/// Checking that text read from a file is UTF-8, and showing bytes that are not in a
/// message. Readers refuse names (CSV header cells, text cells, YAML files) that are not
/// UTF-8 with the file, line and byte, instead of passing the bytes on into outputs,
/// messages and run.json.

#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

namespace kinelab {

/// The offset of the first byte of `text` that does not begin (or continue) a well-formed
/// UTF-8 sequence (RFC 3629: no overlong forms, no surrogates, at most U+10FFFF), or
/// std::string_view::npos when all of it is UTF-8.
inline std::size_t first_invalid_utf8(std::string_view text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = s[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) len = 2;
    else if (c == 0xE0) len = 3, lo = 0xA0;
    else if (c == 0xED) len = 3, hi = 0x9F;
    else if (c >= 0xE1 && c <= 0xEF) len = 3;
    else if (c == 0xF0) len = 4, lo = 0x90;
    else if (c == 0xF4) len = 4, hi = 0x8F;
    else if (c >= 0xF1 && c <= 0xF3) len = 4;
    else return i;
    if (i + len > n || s[i + 1] < lo || s[i + 1] > hi) return i;
    for (std::size_t k = 2; k < len; ++k)
      if (s[i + k] < 0x80 || s[i + k] > 0xBF) return i;
    i += len;
  }
  return std::string_view::npos;
}

/// `text` for a message: printable ASCII and well-formed UTF-8 as they are, every other
/// byte (control characters, bytes that are not UTF-8) as \xNN; at most `max_bytes` bytes
/// of `text`, then "...".
inline std::string printable_text(std::string_view text, std::size_t max_bytes = 60) {
  std::string out;
  const bool cut = text.size() > max_bytes;
  if (cut) text = text.substr(0, max_bytes);
  while (!text.empty()) {
    const std::size_t bad = first_invalid_utf8(text);
    const std::string_view good = text.substr(0, bad);
    for (char c : good) {
      const auto u = static_cast<unsigned char>(c);
      if (u < 0x20 || u == 0x7F) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\x%02X", u);
        out += buf;
      } else {
        out.push_back(c);
      }
    }
    if (bad == std::string_view::npos) break;
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02X", static_cast<unsigned char>(text[bad]));
    out += buf;
    text.remove_prefix(bad + 1);
  }
  return cut ? out + "..." : out;
}

}  // namespace kinelab
