#pragma once
/// \file
/// Reading YAML into kinelab::Value trees that remember line and column.

#include <filesystem>
#include <string>

#include <kinelab/value.hpp>

#include "kinelab/host/config_error.hpp"

namespace kinelab::host {

/// Parses YAML text. Plain scalars are typed as YAML 1.2's core schema does (null, true/false,
/// integers, floats including .inf/.nan); quoted scalars are strings. Duplicate map keys are
/// errors. Throws ConfigError naming `file`, line and column.
Value parse_yaml(const std::string& text, const std::filesystem::path& file);

/// Reads and parses a YAML file; a file that cannot be read is a ConfigError too.
Value load_yaml_file(const std::filesystem::path& file);

/// Parses one value given on the command line (--set x.y=VALUE): "3", "[1, 2]", "abc".
Value parse_yaml_scalar(const std::string& text, const std::string& origin);

/// The location of a value read from `file`.
inline SourceLocation location_of(const Value& v, const std::filesystem::path& file) {
  return SourceLocation{file, v.line, v.column, {}};
}

}  // namespace kinelab::host
