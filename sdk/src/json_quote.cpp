#include <cstdio>

#include "kinelab/json.hpp"
#include "kinelab/utf8_text.hpp"

namespace kinelab {

std::string json_quote(std::string_view text) {
  std::string out = "\"";
  out.reserve(text.size() + 2);
  // A byte that is not part of a well-formed sequence (a plugin's message carrying Latin-1,
  // a cut multi-byte name) becomes U+FFFD, so the file always parses; the stock readers
  // refuse such names before they get here.
  while (!text.empty()) {
    const std::size_t bad = first_invalid_utf8(text);
    for (const unsigned char c : text.substr(0, bad)) {
      switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        default:
          if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            out += buf;
          } else {
            out.push_back(static_cast<char>(c));
          }
      }
    }
    if (bad == std::string_view::npos) break;
    out += "\\ufffd";
    text.remove_prefix(bad + 1);
  }
  out.push_back('"');
  return out;
}

}  // namespace kinelab
