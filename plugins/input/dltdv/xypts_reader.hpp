#pragma once
// Reads a DLTdv / Argus `xypts.csv` (columns pt1_cam1_X, pt1_cam1_Y, pt1_cam2_X, ...) into
// one Points2D per camera.

#include <map>
#include <string>
#include <vector>

#include <kinelab/data/points2d.hpp>
#include <kinelab/io/csv_table.hpp>

namespace kinelab_dltdv {

/// How the file's pixel coordinates are converted (see dltdv_plugin.cpp).
enum class Conversion { invalid = 0, keep, bottom_left, top_left };

/// What the stage was configured with.
struct ReadOptions {
  double fps = 0.0;                           ///< frame rate of the (already synchronised) rows
  std::vector<std::string> landmarks;         ///< names for pt1..ptN; empty: the file's track names
  std::vector<std::string> cameras;           ///< names for cam1..camN; empty: cam1..camN
  Conversion conversion = Conversion::keep;
  std::map<std::string, int> image_height_px; ///< per camera name; required for bottom_left
};

/// The file's layout: track names in order and the number of cameras.
struct XyptsLayout {
  std::vector<std::string> tracks;  ///< e.g. pt1, pt2 (DLTdv) or Argus track names
  int cameras = 0;                  ///< number of cameras
  /// column of (track, camera, axis): columns[(track * cameras + camera) * 2 + axis]
  std::vector<std::size_t> columns;
};

/// Parses the header. Throws kinelab::DataError when a column is not <track>_cam<k>_<X|Y>
/// (also accepted: <track>_cam_<k>_<x|y>), or a (track, camera, axis) is missing or twice.
XyptsLayout parse_xypts_header(const kinelab::io::CsvTable& table);

/// Converts the whole table. Row r of the file is frame r + 1 (DLTdv numbers frames from
/// 1). Throws kinelab::DataError for bad data or names that do not fit the file.
std::vector<kinelab::Points2D> read_xypts(const kinelab::io::CsvTable& table, const ReadOptions& options);

}  // namespace kinelab_dltdv
