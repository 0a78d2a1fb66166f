#pragma once
/// \file
/// JSON text (RFC 8259) for the files kinelab writes and reads back: string literals for
/// the writers (the host's run.json, the manifests, the series JSON side files), and a small
/// strict reader into kinelab::Value (the host's run.json and summary.json in `kinelab
/// batch`, a stage's side files such as sync.json in the report plugin), several times
/// cheaper than reading them as YAML.

#include <filesystem>
#include <string>
#include <string_view>

#include "kinelab/sdk_export.hpp"
#include "kinelab/value.hpp"

namespace kinelab {

/// `text` as a JSON string literal: quoted, `"` `\\` and control characters escaped, and
/// every byte that is not part of well-formed UTF-8 replaced by U+FFFD, so the JSON text is
/// always valid (RFC 8259 requires UTF-8).
KINELAB_SDK_EXPORT std::string json_quote(std::string_view text);

/// Parses `text` as one JSON value. Integers without fraction or exponent that fit in
/// int64 are integers, other numbers doubles; objects keep their key order; \u escapes are
/// decoded to UTF-8 (surrogate pairs included). Throws kinelab::DataError
/// "SOURCE:LINE: not valid JSON at byte N: WHAT" on malformed text, trailing bytes, or
/// nesting deeper than 256.
KINELAB_SDK_EXPORT Value parse_json(std::string_view text, const std::string& source);

/// parse_json of a file's bytes; throws kinelab::DataError when it cannot be read.
KINELAB_SDK_EXPORT Value load_json_file(const std::filesystem::path& file);

}  // namespace kinelab
