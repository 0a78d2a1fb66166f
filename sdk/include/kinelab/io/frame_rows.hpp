#pragma once
/// \file
/// Frame-number columns: the rows of a trajectory file mapped onto consecutive frames.
/// Frame numbers must be whole and strictly increasing; frames the file skips become
/// missing rows (so frame f is always row f − first_frame of the result).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "kinelab/io/csv_table.hpp"
#include "kinelab/toolkit_export.hpp"

namespace kinelab::io {

/// Where each data row of a file goes on a run of consecutive frames.
struct FrameRows {
  std::int64_t first_frame = 0;        ///< frame number of the first data row
  std::int64_t frames = 0;             ///< last frame − first frame + 1
  std::vector<std::int64_t> row_of;    ///< per data row: its frame − first_frame
};

/// Reads `column` of `table` as frame numbers. Throws DataError ("file:line: ...") when
/// the table has no data rows, a frame cell is empty or not a whole number, frame numbers
/// do not increase, or they jump so far that the frames would need over 10× the file's
/// rows plus 100000 (almost always a typo in a frame number).
KINELAB_TOOLKIT_EXPORT FrameRows frame_rows(const CsvTable& table, std::size_t column);

}  // namespace kinelab::io
