// DLTdv / easyWand coefficient files: 11 rows (L1..L11) × one column per camera, no header.
#include <cmath>
#include <ostream>
#include <set>
#include <string>

#include "kinelab/error.hpp"
#include "kinelab/io/calibration_file.hpp"
#include "kinelab/io/csv_table.hpp"
#include "kinelab/io/csv_writer.hpp"

namespace kinelab::io {

void write_dlt_coefs_csv(std::ostream& out, const CameraSet& set) {
  CsvWriter w(out);
  for (int row = 0; row < 11; ++row) {
    for (const auto& c : set.cameras) w.cell(c.dlt[row]);
    w.end_row();
  }
  w.finish();
}

CameraSet read_dlt_coefs_csv(const std::filesystem::path& file, const std::vector<std::string>& camera_names) {
  CsvReadOptions options;
  options.header_rows = 0;
  const CsvTable t = read_csv(file, options);
  const std::string source = file.string();
  if (t.rows != 11)
    throw DataError(source + ": " + std::to_string(t.rows) +
                    " rows; a DLT coefficient file has 11 (L1..L11, one column per camera)" +
                    (t.rows == 12 ? ". A 12th row is not part of DLTdv's layout (L12 = 1 is implied)" : ""));
  if (!camera_names.empty() && camera_names.size() != t.columns)
    throw DataError(source + ": " + std::to_string(t.columns) + " camera column" + (t.columns == 1 ? "" : "s") +
                    " but " + std::to_string(camera_names.size()) +
                    " camera names were given; give one name per column, in column order");
  std::set<std::string> seen;
  for (const auto& n : camera_names)
    if (!seen.insert(n).second) throw DataError(source + ": camera name '" + n + "' is given twice");
  CameraSet set;
  for (std::size_t c = 0; c < t.columns; ++c) {
    CameraCalibration cam;
    cam.name = camera_names.empty() ? "cam" + std::to_string(c + 1) : camera_names[c];
    cam.parameters = 11;
    for (std::size_t r = 0; r < 11; ++r) {
      const double v = t.at(r, c);
      if (!std::isfinite(v))
        throw DataError(t.where(r) + ": L" + std::to_string(r + 1) + " of camera " + std::to_string(c + 1) +
                        " is empty or not a number; every camera needs all 11 coefficients");
      cam.dlt[static_cast<Eigen::Index>(r)] = v;
    }
    set.cameras.push_back(std::move(cam));
  }
  return set;
}

}  // namespace kinelab::io
