#pragma once
/// \file
/// Checking parameter values against their declarations. The checks live in the SDK
/// (kinelab/params.hpp: check_param_value, resolve_param_paths, describe_param,
/// check_params) so that the host and the testing kit (kinelab/testing.hpp) refuse and fill
/// parameters with one implementation; the host uses them through these names.

#include <filesystem>
#include <optional>
#include <string>

#include <kinelab/params.hpp>

namespace kinelab::host {

using kinelab::check_param_value;
using kinelab::describe_param;

/// `value` with path strings (type path / path_map) made absolute against `base_dir`.
Value resolve_paths(const ParamSpec& spec, const Value& value, const std::filesystem::path& base_dir);

}  // namespace kinelab::host
