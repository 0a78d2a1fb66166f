#include "xypts_reader.hpp"

#include <cctype>
#include <cmath>
#include <optional>

#include <kinelab/error.hpp>

namespace kinelab_dltdv {
namespace {

using kinelab::DataError;

struct ColumnName {
  std::string track;
  int camera = 0;  // 1-based
  int axis = 0;    // 0 = X, 1 = Y
};

/// "<track>_cam<k>_<X|Y>" or "<track>_cam_<k>_<x|y>", or nothing.
std::optional<ColumnName> parse_column(const std::string& name) {
  if (name.size() < 8) return std::nullopt;
  const char axis = name.back();
  ColumnName out;
  if (axis == 'X' || axis == 'x') out.axis = 0;
  else if (axis == 'Y' || axis == 'y') out.axis = 1;
  else return std::nullopt;
  std::size_t p = name.size() - 1;
  if (name[--p] != '_') return std::nullopt;
  const std::size_t digits_end = p;
  while (p > 0 && std::isdigit(static_cast<unsigned char>(name[p - 1]))) --p;
  if (p == digits_end || digits_end - p > 6) return std::nullopt;
  out.camera = std::stoi(name.substr(p, digits_end - p));
  if (p > 0 && name[p - 1] == '_') --p;  // Argus style "cam_1"
  if (p < 3 || name.compare(p - 3, 3, "cam") != 0) return std::nullopt;
  p -= 3;
  if (p < 2 || name[p - 1] != '_') return std::nullopt;
  out.track = name.substr(0, p - 1);
  if (out.camera < 1) return std::nullopt;
  return out;
}

}  // namespace

XyptsLayout parse_xypts_header(const kinelab::io::CsvTable& table) {
  const auto& names = table.names();
  const std::string at = table.source + ":1";
  if (names.empty() || (names.size() == 1 && names[0].empty()))
    throw DataError(at + ": no columns; expected pt1_cam1_X,pt1_cam1_Y,pt1_cam2_X,...");
  std::vector<ColumnName> parsed;
  parsed.reserve(names.size());
  XyptsLayout layout;
  for (std::size_t c = 0; c < names.size(); ++c) {
    auto col = parse_column(names[c]);
    if (!col)
      throw DataError(at + ": column " + std::to_string(c + 1) + " '" + names[c] +
                      "' is not <point>_cam<k>_X or <point>_cam<k>_Y (a DLTdv/Argus xypts file has only those)");
    bool known = false;
    for (const auto& t : layout.tracks) known = known || t == col->track;
    if (!known) layout.tracks.push_back(col->track);
    layout.cameras = std::max(layout.cameras, col->camera);
    parsed.push_back(*col);
  }
  const std::size_t tracks = layout.tracks.size();
  const auto cams = static_cast<std::size_t>(layout.cameras);
  // A complete file has exactly tracks × cameras × 2 columns. Far more slots than columns
  // (a camera number such as cam999999) is refused before the layout is sized by it; up to
  // twice as many are mapped, so that a missing or doubled column is named below.
  if (cams > names.size() || tracks * cams > names.size())
    throw DataError(at + ": " + std::to_string(names.size()) + " columns for " + std::to_string(tracks) +
                    " points and " + std::to_string(cams) + " cameras (the highest camera number); every point "
                    "needs an X and a Y column for every camera, numbered cam1, cam2, ...");
  constexpr std::size_t kUnset = static_cast<std::size_t>(-1);
  layout.columns.assign(tracks * cams * 2, kUnset);
  for (std::size_t c = 0; c < parsed.size(); ++c) {
    std::size_t t = 0;
    while (layout.tracks[t] != parsed[c].track) ++t;
    auto& slot = layout.columns[(t * cams + static_cast<std::size_t>(parsed[c].camera - 1)) * 2 +
                                static_cast<std::size_t>(parsed[c].axis)];
    if (slot != kUnset)
      throw DataError(at + ": column " + std::to_string(c + 1) + " '" + names[c] + "' appears twice (also column " +
                      std::to_string(slot + 1) + ")");
    slot = c;
  }
  for (std::size_t t = 0; t < tracks; ++t)
    for (std::size_t k = 0; k < cams; ++k)
      for (int a = 0; a < 2; ++a)
        if (layout.columns[(t * cams + k) * 2 + static_cast<std::size_t>(a)] == kUnset)
          throw DataError(at + ": no column for point '" + layout.tracks[t] + "', camera " + std::to_string(k + 1) +
                          ", " + (a == 0 ? "X" : "Y") + " (every point needs X and Y for every camera)");
  return layout;
}

std::vector<kinelab::Points2D> read_xypts(const kinelab::io::CsvTable& table, const ReadOptions& options) {
  const XyptsLayout layout = parse_xypts_header(table);
  const std::string at = table.source + ":1";
  const auto tracks = static_cast<Eigen::Index>(layout.tracks.size());
  const int cams = layout.cameras;
  if (!options.landmarks.empty() && options.landmarks.size() != layout.tracks.size())
    throw DataError(at + ": the file has " + std::to_string(layout.tracks.size()) + " points but `landmarks` names " +
                    std::to_string(options.landmarks.size()) + "; give one name per point, in the file's order");
  if (!options.cameras.empty() && options.cameras.size() != static_cast<std::size_t>(cams))
    throw DataError(at + ": the file has " + std::to_string(cams) + " cameras but `cameras` names " +
                    std::to_string(options.cameras.size()) + "; give one name per camera (cam1, cam2, ...)");
  if (table.rows == 0) throw DataError(table.source + ": no data rows after the header");

  std::vector<kinelab::Points2D> out(static_cast<std::size_t>(cams));
  for (int k = 0; k < cams; ++k) {
    auto& p = out[static_cast<std::size_t>(k)];
    p.camera = options.cameras.empty() ? "cam" + std::to_string(k + 1) : options.cameras[static_cast<std::size_t>(k)];
    p.landmarks = options.landmarks.empty() ? layout.tracks : options.landmarks;
    p.fps = options.fps;
    p.first_frame = 1;  // DLTdv numbers frames from 1 (MATLAB)
    p.t0_s = 1.0 / options.fps;
    p.resize_missing(static_cast<Eigen::Index>(table.rows));
  }

  for (int k = 0; k < cams; ++k) {
    auto& p = out[static_cast<std::size_t>(k)];
    double u_offset = 0.0, v_offset = 0.0, v_sign = 1.0;
    switch (options.conversion) {
      case Conversion::keep: break;
      case Conversion::bottom_left: {
        const auto it = options.image_height_px.find(p.camera);
        if (it == options.image_height_px.end())
          throw DataError("camera '" + p.camera +
                          "' has no image_height; origin: bottom-left needs the image height of every camera");
        p.image_height_px = it->second;
        // DLTdv 1-7 / Argus: MATLAB pixel centres 1..W left to right and 1..H bottom to
        // top. Row j from the top (0-based) has y = H - j: v = H - y, u = x - 1.
        u_offset = -1.0;
        v_offset = it->second;
        v_sign = -1.0;
        break;
      }
      case Conversion::top_left:
        // DLTdv 8: MATLAB pixel centres 1..W, 1..H from the top: u = x - 1, v = y - 1.
        u_offset = -1.0;
        v_offset = -1.0;
        break;
      case Conversion::invalid: break;
    }
    if (const auto it = options.image_height_px.find(p.camera); it != options.image_height_px.end())
      p.image_height_px = it->second;
    const auto cams_z = static_cast<std::size_t>(cams);
    const auto values = table.values();  // one span for the loops (at() is for a few cells)
    for (Eigen::Index t = 0; t < tracks; ++t) {
      const std::size_t base = (static_cast<std::size_t>(t) * cams_z + static_cast<std::size_t>(k)) * 2;
      const std::size_t cx = layout.columns[base], cy = layout.columns[base + 1];
      for (std::size_t r = 0; r < table.rows; ++r) {
        const double x = values[r * table.columns + cx], y = values[r * table.columns + cy];
        if (std::isnan(x) || std::isnan(y)) continue;
        const auto row = static_cast<Eigen::Index>(r);
        p.uv_px(row, 2 * t) = x + u_offset;
        p.uv_px(row, 2 * t + 1) = v_offset + v_sign * y;
      }
    }
  }
  return out;
}

}  // namespace kinelab_dltdv
