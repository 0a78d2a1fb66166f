#include "deeplabcut_reader.hpp"

#include <charconv>
#include <cmath>
#include <vector>

#include <kinelab/error.hpp>
#include <kinelab/io/frame_rows.hpp>

namespace kinelab_deeplabcut {
namespace {

using kinelab::DataError;

std::string lower(std::string s) {
  for (auto& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

/// First cell of a line, trimmed, lower case.
std::string first_cell(std::string_view line) {
  const auto comma = line.find(',');
  std::string_view cell = line.substr(0, comma);
  while (!cell.empty() && (cell.front() == ' ' || cell.front() == '"' || cell.front() == '\xEF' ||
                           cell.front() == '\xBB' || cell.front() == '\xBF'))
    cell.remove_prefix(1);
  while (!cell.empty() && (cell.back() == ' ' || cell.back() == '"' || cell.back() == '\r')) cell.remove_suffix(1);
  return lower(std::string(cell));
}

}  // namespace

std::size_t count_header_rows(std::string_view text, const std::string& source) {
  std::size_t rows = 0;
  std::size_t pos = 0;
  while (pos < text.size() && rows < 8) {
    const auto nl = text.find('\n', pos);
    const std::string_view line = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    const std::string cell = first_cell(line);
    if (rows == 0 && cell != "scorer")
      throw DataError(source + ":1: a DeepLabCut CSV starts with a 'scorer' row (then bodyparts and coords), found '" +
                      cell + "'");
    if (cell != "scorer" && cell != "individuals" && cell != "bodyparts" && cell != "coords") break;
    ++rows;
    if (cell == "coords") return rows;
    if (nl == std::string_view::npos) break;
    pos = nl + 1;
  }
  throw DataError(source + ":" + std::to_string(rows + 1) +
                  ": expected the header rows scorer, [individuals,] bodyparts, coords; no 'coords' row found");
}

void check_frame_index(std::string_view text, std::size_t header_rows, const std::string& source) {
  std::size_t pos = 0, line = 0;
  while (pos < text.size()) {
    const auto nl = text.find('\n', pos);
    const std::string_view l = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    ++line;
    pos = nl == std::string_view::npos ? text.size() : nl + 1;
    if (line <= header_rows) continue;
    if (l.find_first_not_of(" \t\r") == std::string_view::npos) continue;  // blank line
    const std::string cell = first_cell(l);
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
    if (ec != std::errc() || ptr != cell.data() + cell.size())
      throw DataError(source + ":" + std::to_string(line) + ": the first cell '" + cell +
                      "' is not a frame number; input.deeplabcut reads the CSV of an analysed video (labeled-data "
                      "CollectedData files list images, not frames)");
    return;
  }
}

kinelab::Points2D read_deeplabcut(const kinelab::io::CsvTable& table, const ReadOptions& options, ReadReport& report) {
  const auto& headers = table.headers;
  const std::size_t n_headers = headers.size();
  const std::size_t columns = table.columns;
  auto header_row = [&](const char* name) -> const std::vector<std::string>* {
    for (const auto& h : headers)
      if (!h.empty() && lower(h[0]) == name) return &h;
    return nullptr;
  };
  const auto* bodyparts = header_row("bodyparts");
  const auto* coords = header_row("coords");
  const auto* individuals = header_row("individuals");
  if (!bodyparts || !coords)
    throw DataError(table.source + ": the header needs a 'bodyparts' and a 'coords' row");
  if (columns < 4 || (columns - 1) % 3 != 0)
    throw DataError(table.source + ":" + std::to_string(n_headers) + ": expected the index column then x, y, "
                    "likelihood per body part; found " + std::to_string(columns) + " columns");
  if (!options.individual.empty() && !individuals)
    throw DataError(table.source + ": `individual` is set but the file has no 'individuals' header row "
                    "(it is a single-animal file)");

  // Distinct individuals decide whether names need the individual's prefix.
  std::vector<std::string> distinct;
  if (individuals)
    for (std::size_t c = 1; c < columns; c += 3) {
      bool known = false;
      for (const auto& d : distinct) known = known || d == (*individuals)[c];
      if (!known) distinct.push_back((*individuals)[c]);
    }
  if (!options.individual.empty()) {
    bool known = false;
    for (const auto& d : distinct) known = known || d == options.individual;
    if (!known) {
      std::string list;
      for (const auto& d : distinct) list += (list.empty() ? "" : ", ") + d;
      throw DataError(table.source + ": individual '" + options.individual + "' is not in the file (it has " + list + ")");
    }
  }

  kinelab::Points2D points;
  points.camera = options.camera;
  points.fps = options.fps;
  std::vector<std::size_t> first_column;  // x column of each kept landmark
  const std::string coords_at = table.source + ":" + std::to_string(n_headers);
  for (std::size_t c = 1; c < columns; c += 3) {
    const char* expected[3] = {"x", "y", "likelihood"};
    for (std::size_t k = 0; k < 3; ++k)
      if (lower((*coords)[c + k]) != expected[k])
        throw DataError(coords_at + ": column " + std::to_string(c + k + 1) + " of the coords row is '" +
                        (*coords)[c + k] + "', expected '" + expected[k] + "' (x, y, likelihood per body part)");
    const std::string& part = (*bodyparts)[c];
    if ((*bodyparts)[c + 1] != part || (*bodyparts)[c + 2] != part ||
        (individuals && ((*individuals)[c + 1] != (*individuals)[c] || (*individuals)[c + 2] != (*individuals)[c])))
      throw DataError(table.source + ": columns " + std::to_string(c + 1) + "-" + std::to_string(c + 3) +
                      " do not belong to one body part ('" + part + "', '" + (*bodyparts)[c + 1] + "', '" +
                      (*bodyparts)[c + 2] + "')");
    std::string name = part;
    if (individuals) {
      const std::string& who = (*individuals)[c];
      if (!options.individual.empty() && who != options.individual) continue;
      if (options.individual.empty() && distinct.size() > 1) name = who + "_" + part;
    }
    for (const auto& l : points.landmarks)
      if (l == name) throw DataError(table.source + ": body part '" + name + "' appears twice");
    points.landmarks.push_back(name);
    first_column.push_back(c);
  }

  const auto frames = kinelab::io::frame_rows(table, 0);
  points.first_frame = frames.first_frame;
  points.t0_s = static_cast<double>(frames.first_frame) / options.fps;
  points.resize_missing(static_cast<Eigen::Index>(frames.frames));
  const double* const values = table.values().data();  // once: values() is not inline
  for (std::size_t r = 0; r < table.rows; ++r) {
    const double* in = values + r * table.columns;
    double* out = points.uv_px.row(static_cast<Eigen::Index>(frames.row_of[r])).data();
    for (std::size_t l = 0; l < first_column.size(); ++l) {
      const double x = in[first_column[l]], y = in[first_column[l] + 1], p = in[first_column[l] + 2];
      if (std::isnan(x) || std::isnan(y) || std::isnan(p)) continue;
      ++report.detections;
      if (p < options.min_likelihood) {
        ++report.below_threshold;
        continue;
      }
      // DeepLabCut's pixel convention is kinelab's (top-left, 0-based pixel centres).
      out[2 * l] = x;
      out[2 * l + 1] = y;
    }
  }
  return points;
}

}  // namespace kinelab_deeplabcut
