#include "points2d_csv_reader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <system_error>
#include <thread>
#include <vector>

#include <kinelab/error.hpp>
#include <kinelab/io/frame_rows.hpp>

namespace kinelab_points2d {
namespace {

bool ends_with_axis(const std::string& name, char axis) {
  return name.size() > 2 && name[name.size() - 2] == '_' &&
         (name.back() == axis || name.back() == static_cast<char>(axis - 'a' + 'A'));
}

std::string lower(std::string s) {
  for (auto& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

}  // namespace

kinelab::Points2D read_points2d(const kinelab::io::CsvTable& table, const ReadOptions& options, ReadReport& report) {
  using kinelab::DataError;
  const auto& names = table.names();
  const std::string header_at = table.source + ":1";  // the header is the first line
  if (names.empty() || lower(names[0]) != "frame")
    throw DataError(header_at + ": the first column must be 'frame' (header frame,<landmark>_x,<landmark>_y,...), found '" +
                    (names.empty() ? std::string() : names[0]) + "'");
  if (names.size() < 3 || (names.size() - 1) % 2 != 0)
    throw DataError(header_at + ": expected frame followed by <landmark>_x,<landmark>_y pairs, found " +
                    std::to_string(names.size()) + " columns");

  kinelab::Points2D points;
  points.camera = options.camera;
  points.fps = options.fps;
  std::set<std::string> seen;
  for (std::size_t c = 1; c + 1 < names.size(); c += 2) {
    const std::string& xname = names[c];
    const std::string& yname = names[c + 1];
    if (!ends_with_axis(xname, 'x'))
      throw DataError(header_at + ": column " + std::to_string(c + 1) + " '" + xname +
                      "' should be '<landmark>_x' (pairs of <landmark>_x,<landmark>_y follow 'frame')");
    const std::string landmark = xname.substr(0, xname.size() - 2);
    if (!ends_with_axis(yname, 'y') || yname.substr(0, yname.size() - 2) != landmark)
      throw DataError(header_at + ": column " + std::to_string(c + 2) + " '" + yname + "' should be '" + landmark +
                      "_y' (it follows '" + xname + "')");
    if (!seen.insert(landmark).second)
      throw DataError(header_at + ": landmark '" + landmark + "' appears twice in the header");
    points.landmarks.push_back(landmark);
  }

  const auto frames = kinelab::io::frame_rows(table, 0);
  points.first_frame = frames.first_frame;
  points.t0_s = static_cast<double>(frames.first_frame) / options.fps;
  if (options.image_height_px > 0) points.image_height_px = options.image_height_px;
  const Eigen::Index landmarks = points.landmark_count();
  // Every cell of a frame that has a row is written below; only frames the file skips need
  // the missing value beforehand (most files skip none: no filling pass then).
  if (static_cast<std::size_t>(frames.frames) == table.rows)
    points.uv_px.resize(static_cast<Eigen::Index>(frames.frames), 2 * landmarks);
  else
    points.resize_missing(static_cast<Eigen::Index>(frames.frames));

  const bool flip = options.origin == Origin::bottom_left;
  // Bottom-left files: the pixel row counted from the bottom (0-based centres) is
  // image_height − 1 − row counted from the top, see points2d_plugin.cpp.
  const double flip_base = static_cast<double>(options.image_height_px) - 1.0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double* const values = table.values().data();  // once: values() is not inline
  auto copy_rows = [&](std::size_t r0, std::size_t r1, ReadReport& part) {
    for (std::size_t r = r0; r < r1; ++r) {
      const double* in = values + r * table.columns + 1;
      double* out = points.uv_px.row(static_cast<Eigen::Index>(frames.row_of[r])).data();
      for (Eigen::Index l = 0; l < landmarks; ++l) {
        const double u = in[2 * l];
        const double v = in[2 * l + 1];
        if (std::isnan(u) || std::isnan(v)) {
          if (std::isnan(u) != std::isnan(v)) {
            if (part.half_missing == 0) part.first_half_missing_row = r;
            ++part.half_missing;
          }
          out[2 * l] = out[2 * l + 1] = nan;  // missing (NaN in both)
          continue;
        }
        out[2 * l] = u;
        out[2 * l + 1] = flip ? flip_base - v : v;
        ++part.digitized;
      }
    }
  };
  // Row ranges side by side (the copy is mostly first touches of the new matrix's pages);
  // the parts' reports are joined in row order.
  constexpr std::size_t kMinRowsPerThread = 8192;
  const std::size_t parts = std::clamp<std::size_t>(table.rows / kMinRowsPerThread, 1, std::max(1u, options.threads));
  std::vector<ReadReport> reports(parts);
  std::vector<std::thread> pool;
  for (std::size_t k = 1; k < parts; ++k) {
    const std::size_t r0 = table.rows * k / parts, r1 = table.rows * (k + 1) / parts;
    try {
      pool.emplace_back(copy_rows, r0, r1, std::ref(reports[k]));
    } catch (const std::system_error&) {  // no thread to be had: this one does the part
      copy_rows(r0, r1, reports[k]);
    }
  }
  copy_rows(0, table.rows / parts, reports[0]);
  for (auto& t : pool) t.join();
  for (const auto& part : reports) {
    if (report.half_missing == 0 && part.half_missing > 0) report.first_half_missing_row = part.first_half_missing_row;
    report.half_missing += part.half_missing;
    report.digitized += part.digitized;
  }
  return points;
}

}  // namespace kinelab_points2d
