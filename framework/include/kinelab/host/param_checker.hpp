#pragma once
/// \file
/// Checking parameter values against their declarations.

#include <filesystem>
#include <optional>
#include <string>

#include <kinelab/params.hpp>

namespace kinelab::host {

/// Why `value` does not fit `spec` (type, range, choices), or nothing when it does.
/// E.g. "expected a number in [0.01, inf), got -3".
std::optional<std::string> check_param_value(const ParamSpec& spec, const Value& value);

/// `value` with path strings (type path / path_map) made absolute against `base_dir`.
Value resolve_paths(const ParamSpec& spec, const Value& value, const std::filesystem::path& base_dir);

/// One-line description of a declaration for messages and `describe`:
/// "number, Hz, in [0.01, inf), default 6".
std::string describe_param(const ParamSpec& spec);

}  // namespace kinelab::host
