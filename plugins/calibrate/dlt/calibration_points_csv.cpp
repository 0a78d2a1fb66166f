#include "calibration_points_csv.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <unordered_map>

#include <kinelab/error.hpp>
#include <kinelab/io/csv_table.hpp>
#include <kinelab/number_text.hpp>

namespace kinelab_calibrate_dlt {
namespace {

using kinelab::DataError;
using kinelab::io::CsvTable;

/// Parses a CSV whose column `name` holds text: the header is read first to find it.
CsvTable read_named_table(const std::filesystem::path& file, const std::string& layout) {
  const std::string text = kinelab::io::read_text_file(file);
  const std::string_view first_line = std::string_view(text).substr(0, text.find('\n'));
  const CsvTable header = kinelab::io::parse_csv(first_line, file.string());
  const auto name_column = header.column("name");
  if (!name_column) throw DataError(file.string() + ":1: no 'name' column; the file must have the header " + layout);
  kinelab::io::CsvReadOptions options;
  options.text_columns = {*name_column};
  return kinelab::io::parse_csv(text, file.string(), options);
}

std::size_t need_column(const CsvTable& t, std::string_view upper, std::string_view lower, const std::string& layout) {
  if (auto c = t.column(upper)) return *c;
  if (auto c = t.column(lower)) return *c;
  throw DataError(t.source + ":1: no '" + std::string(upper) + "' column; the file must have the header " + layout);
}

std::string coordinate_text(double v) { return std::isnan(v) ? "empty" : kinelab::number_text(v); }

}  // namespace

ControlPoints read_control_points(const std::filesystem::path& file, double units_per_metre) {
  const std::string layout = "name,X,Y,Z";
  const CsvTable t = read_named_table(file, layout);
  const std::size_t name_col = *t.column("name");
  const std::size_t cols[3] = {need_column(t, "X", "x", layout), need_column(t, "Y", "y", layout),
                               need_column(t, "Z", "z", layout)};
  ControlPoints cp;
  cp.source = t.source;
  cp.xyz_m.resize(3, static_cast<Eigen::Index>(t.rows));
  std::unordered_map<std::string, std::size_t> seen;
  for (std::size_t r = 0; r < t.rows; ++r) {
    const std::string& name = t.text_at(r, name_col);
    if (name.empty()) throw DataError(t.where(r) + ": a control point without a name");
    if (const auto it = seen.find(name); it != seen.end())
      throw DataError(t.where(r) + ": control point '" + name + "' appears twice (first on line " +
                      std::to_string(t.line_numbers[it->second]) + "); names must be unique");
    seen.emplace(name, r);
    for (int k = 0; k < 3; ++k) {
      const double v = t.at(r, cols[k]);
      if (!std::isfinite(v))
        throw DataError(t.where(r) + ": control point '" + name + "' has " + coordinate_text(v) + " " + "XYZ"[k] +
                        "; every control point needs X, Y and Z (remove the row if it is unknown)");
      cp.xyz_m(k, static_cast<Eigen::Index>(r)) = v / units_per_metre;
    }
    cp.names.push_back(name);
  }
  if (t.rows == 0) throw DataError(t.source + ": no control points (the file has a header only)");
  cp.last_row = t.where(t.rows - 1);
  return cp;
}

ImagePoints read_image_points(const std::filesystem::path& file, const ControlPoints& control) {
  const std::string layout = "name,u,v";
  const CsvTable t = read_named_table(file, layout);
  const std::size_t name_col = *t.column("name");
  const std::size_t u_col = need_column(t, "u", "U", layout), v_col = need_column(t, "v", "V", layout);
  std::unordered_map<std::string, Eigen::Index> index;
  for (std::size_t i = 0; i < control.names.size(); ++i) index.emplace(control.names[i], static_cast<Eigen::Index>(i));

  ImagePoints ip;
  ip.source = t.source;
  ip.uv_px.setConstant(2, static_cast<Eigen::Index>(control.names.size()), std::numeric_limits<double>::quiet_NaN());
  std::vector<std::size_t> line_of(control.names.size(), 0);
  for (std::size_t r = 0; r < t.rows; ++r) {
    const std::string& name = t.text_at(r, name_col);
    const auto it = index.find(name);
    if (it == index.end())
      throw DataError(t.where(r) + ": '" + name + "' is not a control point in " + control.source +
                      "; image points must use the control points' names");
    const auto i = static_cast<std::size_t>(it->second);
    if (line_of[i] != 0)
      throw DataError(t.where(r) + ": '" + name + "' appears twice (first on line " + std::to_string(line_of[i]) + ")");
    line_of[i] = t.line_numbers[r];
    const double u = t.at(r, u_col), v = t.at(r, v_col);
    if (std::isnan(u) != std::isnan(v))
      throw DataError(t.where(r) + ": '" + name +
                      "' has only one of u, v; give both, or leave both empty when "
                      "this view does not show the point");
    if (std::isnan(u)) continue;
    ip.uv_px(0, it->second) = u;
    ip.uv_px(1, it->second) = v;
    ++ip.digitised;
  }
  if (t.rows > 0) ip.last_row = t.where(t.rows - 1);
  return ip;
}

}  // namespace kinelab_calibrate_dlt
