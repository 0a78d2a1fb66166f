#pragma once
// Reads a DeepLabCut analysis CSV (header rows scorer / [individuals] / bodyparts / coords,
// then frame index, x, y, likelihood per body part) into Points2D.

#include <cstdint>
#include <string>
#include <string_view>

#include <kinelab/data/points2d.hpp>
#include <kinelab/io/csv_table.hpp>

namespace kinelab_deeplabcut {

/// What the stage was configured with.
struct ReadOptions {
  std::string camera;           ///< camera name
  double fps = 0.0;             ///< frame rate
  double min_likelihood = 0.6;  ///< points with a lower likelihood become missing
  std::string individual;       ///< multi-animal files: keep only this individual (empty: all)
};

/// What reading found besides the points.
struct ReadReport {
  std::int64_t detections = 0;       ///< points with x, y and a likelihood
  std::int64_t below_threshold = 0;  ///< of those, dropped for a likelihood under min_likelihood
};

/// Number of header rows of the DeepLabCut CSV `text` (3 single-animal, 4 multi-animal):
/// the leading lines whose first cell is scorer, individuals, bodyparts or coords.
/// Throws kinelab::DataError (naming `source`) when the file does not start with `scorer`.
std::size_t count_header_rows(std::string_view text, const std::string& source);

/// Checks that the first data line after `header_rows` header rows starts with a frame
/// number (labeled-data CollectedData files start with an image path instead). Throws
/// kinelab::DataError naming `source` and the line otherwise.
void check_frame_index(std::string_view text, std::size_t header_rows, const std::string& source);

/// Converts the table (read with count_header_rows() header rows). Throws
/// kinelab::DataError ("file:line: ...") for a malformed header or frame column.
kinelab::Points2D read_deeplabcut(const kinelab::io::CsvTable& table, const ReadOptions& options, ReadReport& report);

}  // namespace kinelab_deeplabcut
