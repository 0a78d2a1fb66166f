#pragma once
/// \file
/// kinelab's CSV format for 3D trajectories (written by export.csv, read by input.points3d).
///
/// Points file: header `frame,time_s,<landmark>_X,<landmark>_Y,<landmark>_Z,...`, one row per
/// frame; positions in metres; an empty cell = missing. `frame` is the frame number on the
/// capture's time base (Points3D::first_frame + row), `time_s` its time
/// (Points3D::time_s(row)) with 15 significant digits (kinelab::time_text: no float noise
/// such as 0.22000000000000003). Positions and residuals are written in the shortest form
/// that reads back to the same double, so write → read is exact; so are fps and t0_s when t0_s
/// is first_frame / fps (else t0_s comes back to 15 significant digits).
///
/// Residuals file: header `frame,time_s,<landmark>_residual_px,<landmark>_cameras,...`: the
/// RMS reprojection residual (px; empty when unknown) and the number of cameras used
/// (0 for missing or interpolated points).

#include <cstdint>
#include <iosfwd>
#include <string>

#include "kinelab/data/points3d.hpp"
#include "kinelab/io/csv_table.hpp"
#include "kinelab/toolkit_export.hpp"

namespace kinelab::io {

/// Writes the points file of `points` to `out`, formatting with up to `threads` threads
/// (the output is the same for any number). `decimals` >= 0 writes positions with that many
/// digits after the point (6 = micrometres) instead of the exact shortest form.
/// Throws kinelab::Error when the stream fails.
KINELAB_TOOLKIT_EXPORT void write_points3d_csv(std::ostream& out, const Points3D& points, unsigned threads = 1,
                                           int decimals = -1);
/// Writes the residuals file of `points` to `out` (same rules as write_points3d_csv;
/// `decimals` applies to the residuals in px).
KINELAB_TOOLKIT_EXPORT void write_residuals_csv(std::ostream& out, const Points3D& points, unsigned threads = 1,
                                            int decimals = -1);

/// How to read a points file.
struct Points3dReadOptions {
  double fps = 0.0;           ///< frame rate; 0: infer it from the time_s column
  double metres_per_unit = 1.0;  ///< scale of the file's coordinates (0.001 for mm)
};

/// What reading found out about the time base.
struct Points3dReadReport {
  bool fps_inferred = false;        ///< fps came from time_s
  bool time_exact = false;          ///< every time_s is t0_s + row / fps as written (15 significant digits)
  double max_time_error_s = 0.0;    ///< largest |time_s − (t0_s + row / fps)|
};

/// Reads a points table (header frame[,time_s],<l>_X,<l>_Y,<l>_Z,...; the axis letters may be
/// lower case). Frames the file skips become missing rows. Without a time_s column the fps
/// option is required and t0_s = first_frame / fps. With one, t0_s is the first row's time
/// and fps is inferred when not given: the first of round(estimate), estimate rounded to
/// 1/1000 Hz, the NTSC form n·1000/1001, and the estimate itself that reproduces every
/// time_s bit for bit, else the one with the smallest deviation if that is under 1 µs.
/// Throws DataError ("file:line: ...") for a malformed header, frame or time column.
KINELAB_TOOLKIT_EXPORT Points3D read_points3d_csv(const CsvTable& table, const Points3dReadOptions& options,
                                              Points3dReadReport* report = nullptr);

/// Fills `points.residual_px` and `points.cameras_used` from a residuals table (written by
/// write_residuals_csv) for the landmarks and frames of `points`. Throws DataError when a
/// landmark's columns are missing or a frame lies outside `points`' frames.
KINELAB_TOOLKIT_EXPORT void read_residuals_csv(const CsvTable& table, Points3D& points);

}  // namespace kinelab::io
