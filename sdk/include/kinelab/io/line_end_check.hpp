#pragma once
/// \file
/// Whether a text file's last line ends with a line end. A file cut short while it was
/// written (a copy that stopped, a digitizer killed mid-save) usually ends in the middle of a
/// line; so does a file whose writer left out the final newline. The two cannot be told
/// apart, so the readers read the last line as it stands and warn (docs/reliability.md).

#include <filesystem>
#include <optional>
#include <string>

#include "kinelab/toolkit_export.hpp"

namespace kinelab::io {

/// When `file` is not empty and its last byte is not '\n', a warning that starts with
/// `where` (the reader's "FILE:LINE" of the last row, CsvTable::where), e.g. "left.csv:3: the
/// last line has no line end: ...". std::nullopt when the file ends with a line end, is
/// empty or cannot be read (the reader itself reports an unreadable file).
KINELAB_TOOLKIT_EXPORT std::optional<std::string> unterminated_last_line(const std::filesystem::path& file,
                                                                         const std::string& where);

}  // namespace kinelab::io
