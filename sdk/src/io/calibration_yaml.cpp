// calibration.yaml format 1 (documented in kinelab/io/calibration_file.hpp): writer and a
// line-based reader of exactly that subset of YAML, with file:line in every error.
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "kinelab/error.hpp"
#include "kinelab/io/calibration_file.hpp"
#include "kinelab/io/csv_table.hpp"
#include "kinelab/io/csv_writer.hpp"

namespace kinelab::io {
namespace {

// ------------------------------------------------------------------ writing

void append_yaml_number(std::string& out, double v) {
  if (std::isnan(v)) {
    out += ".nan";
  } else if (std::isinf(v)) {
    out += v > 0 ? ".inf" : "-.inf";
  } else {
    append_number(out, v);
  }
}

std::string yaml_quoted(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out.push_back('\\');
    out.push_back(c);
  }
  out.push_back('"');
  return out;
}

template <class Vec>
std::string flow_list(const Vec& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) out += ", ";
    append_yaml_number(out, v[i]);
  }
  return out + "]";
}

// ------------------------------------------------------------------ reading

struct Line {
  std::size_t number = 0;  // 1-based
  std::size_t indent = 0;  // leading spaces
  std::string_view text;   // without indentation, comment and trailing spaces
};

[[noreturn]] void fail(const std::string& source, std::size_t line, const std::string& message) {
  throw DataError(source + ":" + std::to_string(line) + ": " + message);
}

/// Strips a comment ('#' at the start or after a space, outside quotes).
std::string_view strip_comment(std::string_view s) {
  char quote = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (quote) {
      if (c == '\\' && quote == '"')
        ++i;
      else if (c == quote)
        quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' && (i == 0 || s[i - 1] == ' ' || s[i - 1] == '\t')) {
      return s.substr(0, i);
    }
  }
  return s;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<Line> split_lines(std::string_view text, const std::string& source) {
  std::vector<Line> lines;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::size_t number = 0;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view raw = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
    ++number;
    std::size_t indent = 0;
    while (indent < raw.size() && raw[indent] == ' ') ++indent;
    if (indent < raw.size() && raw[indent] == '\t')
      fail(source, number, "a tab in the indentation; YAML indents with spaces only");
    const std::string_view body = trim(strip_comment(raw.substr(indent)));
    if (body.empty() || body == "---") continue;
    lines.push_back({number, indent, body});
  }
  return lines;
}

/// Splits "key: value" (value may be empty).
bool split_key(std::string_view s, std::string_view& key, std::string_view& value) {
  const std::size_t colon = s.find(':');
  if (colon == std::string_view::npos || colon == 0) return false;
  if (colon + 1 < s.size() && s[colon + 1] != ' ') return false;
  key = trim(s.substr(0, colon));
  value = trim(s.substr(colon + 1));
  return true;
}

std::optional<double> parse_number(std::string_view s) {
  if (s == ".nan" || s == ".NaN" || s == ".NAN" || s == "nan" || s == "NaN")
    return std::numeric_limits<double>::quiet_NaN();
  if (s == ".inf" || s == "+.inf" || s == ".Inf") return std::numeric_limits<double>::infinity();
  if (s == "-.inf" || s == "-.Inf") return -std::numeric_limits<double>::infinity();
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

double number_value(std::string_view s, const std::string& source, const Line& line, std::string_view key) {
  const auto v = parse_number(s);
  if (!v) fail(source, line.number, "'" + std::string(key) + "' must be a number, got '" + std::string(s) + "'");
  return *v;
}

int integer_value(std::string_view s, const std::string& source, const Line& line, std::string_view key) {
  const double v = number_value(s, source, line, key);
  if (!(v == std::floor(v)) || std::abs(v) > 1e9)
    fail(source, line.number, "'" + std::string(key) + "' must be a whole number, got '" + std::string(s) + "'");
  return static_cast<int>(v);
}

/// A size or a count: a whole number from 0 (0: unknown) up.
int count_value(std::string_view s, const std::string& source, const Line& line, std::string_view key) {
  const int v = integer_value(s, source, line, key);
  if (v < 0) fail(source, line.number, "'" + std::string(key) + "' must be 0 or more, got '" + std::string(s) + "'");
  return v;
}

std::string string_value(std::string_view s, const std::string& source, const Line& line) {
  if (s.empty()) fail(source, line.number, "empty value");
  if (s.front() == '"') {
    std::string out;
    std::size_t i = 1;
    for (; i < s.size() && s[i] != '"'; ++i) {
      if (s[i] == '\\' && i + 1 < s.size()) ++i;
      out.push_back(s[i]);
    }
    if (i != s.size() - 1)
      fail(source, line.number, "unterminated or trailing text after quoted string " + std::string(s));
    return out;
  }
  if (s.front() == '\'') {
    std::string out;
    std::size_t i = 1;
    for (; i < s.size(); ++i) {
      if (s[i] == '\'') {
        if (i + 1 < s.size() && s[i + 1] == '\'') {
          out.push_back('\'');
          ++i;
          continue;
        }
        break;
      }
      out.push_back(s[i]);
    }
    if (i != s.size() - 1)
      fail(source, line.number, "unterminated or trailing text after quoted string " + std::string(s));
    return out;
  }
  return std::string(s);
}

std::vector<double> list_value(std::string_view s, const std::string& source, const Line& line, std::string_view key) {
  if (s.size() < 2 || s.front() != '[' || s.back() != ']')
    fail(source, line.number, "'" + std::string(key) + "' must be a list of numbers on one line, e.g. [1, 2, 3]");
  std::vector<double> out;
  std::string_view body = trim(s.substr(1, s.size() - 2));
  while (!body.empty()) {
    const std::size_t comma = body.find(',');
    const std::string_view item = trim(body.substr(0, comma));
    out.push_back(number_value(item, source, line, key));
    if (comma == std::string_view::npos) break;
    body = body.substr(comma + 1);
    if (trim(body).empty()) fail(source, line.number, "'" + std::string(key) + "' has an empty list item");
  }
  return out;
}

struct CameraEntry {
  CameraCalibration camera;
  std::size_t line = 0;
  bool has_parameters = false, has_dlt = false, has_lens = false;
};

void set_camera_key(CameraEntry& e, std::string_view key, std::string_view value, const std::string& source,
                    const Line& line) {
  auto& c = e.camera;
  if (key == "name") {
    c.name = string_value(value, source, line);
  } else if (key == "parameters") {
    c.parameters = integer_value(value, source, line, key);
    if (c.parameters != 11 && c.parameters != 16)
      fail(source, line.number, "'parameters' must be 11 or 16, got " + std::string(value));
    e.has_parameters = true;
  } else if (key == "dlt") {
    const auto v = list_value(value, source, line, key);
    if (v.size() != 11) fail(source, line.number, "'dlt' needs 11 numbers (L1..L11), got " + std::to_string(v.size()));
    for (int i = 0; i < 11; ++i) c.dlt[i] = v[static_cast<std::size_t>(i)];
    if (!c.dlt.allFinite()) fail(source, line.number, "'dlt' has a non-finite coefficient");
    e.has_dlt = true;
  } else if (key == "lens") {
    const auto v = list_value(value, source, line, key);
    if (v.size() != 5) fail(source, line.number, "'lens' needs 5 numbers (L12..L16), got " + std::to_string(v.size()));
    for (int i = 0; i < 5; ++i) c.lens[i] = v[static_cast<std::size_t>(i)];
    if (!c.lens.allFinite()) fail(source, line.number, "'lens' has a non-finite term");
    e.has_lens = true;
  } else if (key == "image_width_px") {
    c.image_width_px = count_value(value, source, line, key);
  } else if (key == "image_height_px") {
    c.image_height_px = count_value(value, source, line, key);
  } else if (key == "rms_residual_px") {
    c.rms_residual_px = number_value(value, source, line, key);
  } else if (key == "condition_number") {
    c.condition_number = number_value(value, source, line, key);
  } else if (key == "points_used") {
    c.points_used = count_value(value, source, line, key);
  } else {
    fail(source, line.number,
         "unknown camera key '" + std::string(key) +
             "' (known: name, parameters, dlt, lens, image_width_px, image_height_px, rms_residual_px, "
             "condition_number, points_used)");
  }
}

}  // namespace

void write_calibration_yaml(std::ostream& out, const CameraSet& set) {
  std::string s;
  s += "# kinelab calibration (format 1). Per camera the DLT coefficients L1..L11:\n";
  s += "#   u = (L1 X + L2 Y + L3 Z + L4) / (L9 X + L10 Y + L11 Z + 1)\n";
  s += "#   v = (L5 X + L6 Y + L7 Z + L8) / (L9 X + L10 Y + L11 Z + 1)\n";
  s += "# X, Y, Z in metres; u, v in pixels (origin top-left, v down). 16-parameter cameras add\n";
  s += "# lens terms L12..L16 (3 radial, 2 decentering; model in kinelab/math/dlt.hpp).\n";
  s += "kinelab_calibration: 1\n";
  s += "units: m\n";
  s += "pixel_origin: top-left\n";
  s += "cameras:\n";
  for (const auto& c : set.cameras) {
    s += "  - name: " + yaml_quoted(c.name) + "\n";
    s += "    parameters: " + std::to_string(c.parameters) + "\n";
    s += "    dlt: " + flow_list(c.dlt) + "\n";
    if (c.parameters == 16) s += "    lens: " + flow_list(c.lens) + "\n";
    s += "    image_width_px: " + std::to_string(c.image_width_px) + "\n";
    s += "    image_height_px: " + std::to_string(c.image_height_px) + "\n";
    s += "    rms_residual_px: ";
    append_yaml_number(s, c.rms_residual_px);
    s += "\n    condition_number: ";
    append_yaml_number(s, c.condition_number);
    s += "\n    points_used: " + std::to_string(c.points_used) + "\n";
  }
  out.write(s.data(), static_cast<std::streamsize>(s.size()));
  if (!out) throw Error("calibration.yaml could not be written");
}

CameraSet parse_calibration_yaml(std::string_view text, const std::string& source) {
  const std::vector<Line> lines = split_lines(text, source);
  bool has_version = false, in_cameras = false, has_cameras = false;
  std::vector<CameraEntry> entries;
  std::size_t item_indent = 0;
  for (const Line& line : lines) {
    std::string_view key, value;
    const bool item_start = line.text.front() == '-' && (line.text.size() == 1 || line.text[1] == ' ');
    // A sequence may sit at the key's own indentation ("cameras:\n- name: a").
    if (line.indent == 0 && !(in_cameras && item_start)) {
      in_cameras = false;
      if (!split_key(line.text, key, value))
        fail(source, line.number, "expected 'key: value', got '" + std::string(line.text) + "'");
      if (key == "kinelab_calibration") {
        const int v = integer_value(value, source, line, key);
        if (v != 1)
          fail(source, line.number,
               "calibration format " + std::to_string(v) + " is not supported; this kinelab reads format 1");
        has_version = true;
      } else if (key == "units") {
        if (string_value(value, source, line) != "m")
          fail(source, line.number,
               "units must be m (kinelab calibrations are in metres), got '" + std::string(value) + "'");
      } else if (key == "pixel_origin") {
        if (string_value(value, source, line) != "top-left")
          fail(source, line.number,
               "pixel_origin must be top-left (kinelab's convention), got '" + std::string(value) + "'");
      } else if (key == "cameras") {
        if (!value.empty() && value != "[]")
          fail(source, line.number, "'cameras' must be followed by a list of cameras on the next lines");
        in_cameras = true;
        has_cameras = true;
      } else {
        fail(source, line.number,
             "unknown key '" + std::string(key) + "' (known: kinelab_calibration, units, pixel_origin, cameras)");
      }
      continue;
    }
    if (!in_cameras) fail(source, line.number, "unexpected indented line outside 'cameras:'");
    std::string_view body = line.text;
    if (item_start) {
      entries.push_back({});
      entries.back().line = line.number;
      item_indent = line.indent;
      body = trim(body.substr(1));
      if (body.empty()) continue;
    } else if (entries.empty() || line.indent <= item_indent) {  // also ends a list at indent 0
      fail(source, line.number, "expected a camera entry starting with '- name: ...'");
    }
    if (!split_key(body, key, value))
      fail(source, line.number, "expected 'key: value', got '" + std::string(body) + "'");
    set_camera_key(entries.back(), key, value, source, line);
  }
  if (!has_version) fail(source, 1, "not a kinelab calibration: the line 'kinelab_calibration: 1' is missing");
  if (!has_cameras || entries.empty()) fail(source, 1, "no cameras (a 'cameras:' list with at least one camera)");

  CameraSet set;
  std::set<std::string> names;
  for (auto& e : entries) {
    if (e.camera.name.empty()) fail(source, e.line, "camera without a 'name'");
    if (!names.insert(e.camera.name).second) fail(source, e.line, "camera '" + e.camera.name + "' appears twice");
    if (!e.has_parameters) fail(source, e.line, "camera '" + e.camera.name + "' has no 'parameters' (11 or 16)");
    if (!e.has_dlt) fail(source, e.line, "camera '" + e.camera.name + "' has no 'dlt' coefficients");
    if (e.camera.parameters == 16 && !e.has_lens)
      fail(source, e.line, "camera '" + e.camera.name + "' has 16 parameters but no 'lens' terms");
    if (e.camera.parameters == 11 && e.has_lens && !e.camera.lens.isZero())
      fail(source, e.line,
           "camera '" + e.camera.name +
               "' has 11 parameters but non-zero 'lens' terms; "
               "set parameters: 16 or remove 'lens'");
    set.cameras.push_back(std::move(e.camera));
  }
  return set;
}

CameraSet read_calibration_yaml(const std::filesystem::path& file) {
  return parse_calibration_yaml(read_text_file(file), file.string());
}

}  // namespace kinelab::io
