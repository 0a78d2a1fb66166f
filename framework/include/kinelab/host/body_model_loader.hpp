#pragma once
/// \file
/// Loading body models (configs/models/*.yaml).

#include <filesystem>

#include <kinelab/data/body_model.hpp>

namespace kinelab::host {

/// Reads and checks a body model: every segment and link names known landmarks, every
/// `adjacent` names a known segment, mass_centre in [0, 1], no duplicate names.
/// Throws ConfigError naming the file, line and column.
BodyModel load_body_model(const std::filesystem::path& file);

}  // namespace kinelab::host
