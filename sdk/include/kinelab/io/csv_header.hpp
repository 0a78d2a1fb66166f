#pragma once
/// \file
/// The header rows of a CSV file, read without its data: what an input plugin's
/// Stage::describe() reads to name the landmarks (or cameras) a file holds at `validate`
/// time. Same cell rules as csv_table.hpp (quotes, trimmed cells, BOM, CRLF).

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "kinelab/toolkit_export.hpp"

namespace kinelab::io {

/// The first `rows` non-empty lines of `file`, split into cells at `delimiter`. Reads only
/// those lines. Throws DataError when the file cannot be read or has fewer lines.
KINELAB_TOOLKIT_EXPORT std::vector<std::vector<std::string>> read_csv_header(const std::filesystem::path& file,
                                                                         std::size_t rows = 1, char delimiter = ',');

/// Same, or nullopt when the file cannot be read or is too short: for describe(), which
/// leaves such a file "unknown" (the run reports the problem with the file).
KINELAB_TOOLKIT_EXPORT std::optional<std::vector<std::vector<std::string>>> try_read_csv_header(
    const std::filesystem::path& file, std::size_t rows = 1, char delimiter = ',');

/// Landmark names of a header row whose coordinate columns are `<landmark>_<axis>` for the
/// axis letters in `axes` (e.g. "xy" or "XYZ", matched case-insensitively), in order of
/// first appearance; other columns (frame, time_s) are skipped.
KINELAB_TOOLKIT_EXPORT std::vector<std::string> landmarks_of_header(const std::vector<std::string>& names,
                                                                const std::string& axes);

}  // namespace kinelab::io
