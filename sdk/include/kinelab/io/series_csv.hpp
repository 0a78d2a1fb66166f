#pragma once
/// \file
/// kinelab's CSV format for time series (written by export.csv): header
/// `frame,time_s,<series>,...`, one column per series, an empty cell = missing, numbers in
/// the shortest round-trip form; units and descriptions in a JSON sidecar.
///
/// Several SeriesSets on one time base (same fps, same time for the same frame number) are
/// merged into one table over the union of their frames.

#include <iosfwd>
#include <string>
#include <vector>

#include "kinelab/data/series.hpp"
#include "kinelab/toolkit_export.hpp"

namespace kinelab::io {

/// True when `a` and `b` can share one table: the same fps (relative difference under
/// 1e-12) and the same time for the same frame number (within 1 ns).
KINELAB_TOOLKIT_EXPORT bool same_time_base(const SeriesSet& a, const SeriesSet& b);

/// Writes the sets (non-empty, all on one time base, distinct series names) as one table
/// over frames min(first_frame) .. max(last frame). time_s of a frame is
/// t0_s + (frame − first_frame) / fps of the first set, written with 15 significant digits
/// (kinelab::time_text). Values are written in the shortest form that reads back exactly, or
/// with `decimals` (0..15) digits after the point when >= 0. Throws kinelab::Error when the
/// sets are empty, do not share a time base, repeat a series name, or the stream fails.
KINELAB_TOOLKIT_EXPORT void write_series_csv(std::ostream& out, const std::vector<const SeriesSet*>& sets,
                                             int decimals = -1);

/// Writes the JSON sidecar of that table:
/// {"file": ..., "fps": ..., "t0_s": ..., "first_frame": ..., "frames": ...,
///  "columns": [{"name": "frame", "unit": "1", "description": ...},
///              {"name": "time_s", "unit": "s", ...}, {"name": <series>, "unit": ..., ...}]}
KINELAB_TOOLKIT_EXPORT void write_series_json(std::ostream& out, const std::vector<const SeriesSet*>& sets,
                                          const std::string& csv_file_name);

/// `text` as a JSON string literal: kinelab::json_quote (kinelab/json.hpp), kept here for
/// the plugins that call it by this name.
KINELAB_TOOLKIT_EXPORT std::string json_string(const std::string& text);

}  // namespace kinelab::io
