#pragma once
/// \file
/// Calibration files: kinelab's own `calibration.yaml` and DLTdv's `dlt_coefs.csv`.
///
/// ## calibration.yaml (format 1)
/// A small, fixed subset of YAML that any YAML parser reads and that kinelab writes and reads
/// without a YAML library:
/// ```yaml
/// # comments start with '#'
/// kinelab_calibration: 1          # format version, required
/// units: m                        # object coordinates of the coefficients; only m
/// pixel_origin: top-left          # u right, v down, centre of the top-left pixel at (0, 0)
/// cameras:
///   - name: "left"                # required, unique; plain or quoted ("..." or '...')
///     parameters: 11              # 11 or 16, required
///     dlt: [L1, L2, ..., L11]     # required, 11 numbers
///     lens: [L12, L13, L14, L15, L16]   # required when parameters is 16
///     image_width_px: 1920        # optional, 0 = unknown
///     image_height_px: 1080       # optional
///     rms_residual_px: 0.41       # optional (.nan = unknown)
///     condition_number: 12.7      # optional
///     points_used: 24             # optional
/// ```
/// One `key: value` per line; a value is a number, a string or a flow list `[a, b, ...]` of
/// numbers on that line. Unknown keys are errors (a typo never passes silently). Numbers
/// are written in the shortest form that reads back to the same double, so a file read back
/// gives exactly the coefficients written. The lens model of L12..L16 is the one documented
/// in kinelab/math/dlt.hpp. The calibration report (CameraSet::residuals) is not stored.
///
/// ## dlt_coefs.csv (DLTdv / easyWand layout)
/// 11 rows (L1..L11) × one column per camera, comma-separated, no header, as DLTdv5-8 and
/// easyWand write and read it (`dlmread`). It holds no camera names, lens terms or image
/// sizes. The coefficients are in the pixel convention of the image points they were
/// computed from.
///
/// Errors are kinelab::DataError naming the file and line ("calib.yaml:7: ...").

#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "kinelab/data/calibration.hpp"
#include "kinelab/toolkit_export.hpp"

namespace kinelab::io {

/// Writes `set` (its cameras) as calibration.yaml format 1.
KINELAB_TOOLKIT_EXPORT void write_calibration_yaml(std::ostream& out, const CameraSet& set);
/// Parses calibration.yaml text; `source` names it in messages.
KINELAB_TOOLKIT_EXPORT CameraSet parse_calibration_yaml(std::string_view text, const std::string& source);
/// Reads a calibration.yaml file.
KINELAB_TOOLKIT_EXPORT CameraSet read_calibration_yaml(const std::filesystem::path& file);

/// Writes the 11 DLT coefficients of every camera, one column per camera, in the order of
/// `set.cameras`. Lens terms of 16-parameter cameras are not representable and are left out.
KINELAB_TOOLKIT_EXPORT void write_dlt_coefs_csv(std::ostream& out, const CameraSet& set);
/// Reads a DLTdv coefficient file; camera k (column k) is named `camera_names[k]`, or
/// "cam<k+1>" when `camera_names` is empty. Throws DataError when the file does not have
/// 11 rows, a cell is not a number, or the names do not match the columns.
KINELAB_TOOLKIT_EXPORT CameraSet read_dlt_coefs_csv(const std::filesystem::path& file,
                                                const std::vector<std::string>& camera_names = {});

}  // namespace kinelab::io
