#pragma once
// Reads one camera's landmark image coordinates from a `frame,<landmark>_x,<landmark>_y,...`
// table into Points2D.

#include <cstdint>
#include <string>

#include <kinelab/data/points2d.hpp>
#include <kinelab/io/csv_table.hpp>

namespace kinelab_points2d {

/// Vertical origin of the file's pixel coordinates.
enum class Origin { invalid = 0, top_left, bottom_left };

/// What the stage was configured with.
struct ReadOptions {
  std::string camera;           ///< camera name
  double fps = 0.0;             ///< frame rate
  Origin origin = Origin::top_left;
  int image_height_px = 0;      ///< 0 when not given; required for bottom_left
  unsigned threads = 1;         ///< threads to copy the rows with
};

/// What reading found besides the points.
struct ReadReport {
  std::int64_t half_missing = 0;      ///< points with only one of u, v given (made missing)
  std::size_t first_half_missing_row = 0;  ///< data row of the first such point
  std::int64_t digitized = 0;         ///< points with both u and v
};

/// Converts `table` (header `frame,<l>_x,<l>_y,...`) to Points2D. Bottom-left files are
/// flipped as v = (image_height − 1) − v_file (see points2d_plugin.cpp). Throws
/// kinelab::DataError ("file:line: ...") for a malformed header or frame column.
kinelab::Points2D read_points2d(const kinelab::io::CsvTable& table, const ReadOptions& options, ReadReport& report);

}  // namespace kinelab_points2d
