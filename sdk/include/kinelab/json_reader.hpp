#pragma once
/// \file
/// A small strict JSON reader (RFC 8259) into kinelab::Value, for the JSON files kinelab
/// itself wrote and reads back: the host's run.json and summary.json (`kinelab batch`), a
/// stage's side files such as sync.json (the report plugin). Several times cheaper than
/// reading them as YAML.

#include <filesystem>
#include <string>
#include <string_view>

#include "kinelab/sdk_export.hpp"
#include "kinelab/value.hpp"

namespace kinelab {

/// Parses `text` as one JSON value. Integers without fraction or exponent that fit in
/// int64 are integers, other numbers doubles; objects keep their key order; \u escapes are
/// decoded to UTF-8 (surrogate pairs included). Throws kinelab::DataError
/// "SOURCE:LINE: not valid JSON at byte N: WHAT" on malformed text, trailing bytes, or
/// nesting deeper than 256.
KINELAB_SDK_EXPORT Value parse_json(std::string_view text, const std::string& source);

/// parse_json of a file's bytes; throws kinelab::DataError when it cannot be read.
KINELAB_SDK_EXPORT Value load_json_file(const std::filesystem::path& file);

}  // namespace kinelab
