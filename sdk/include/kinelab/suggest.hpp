#pragma once
/// \file
/// "Did you mean" suggestions for misspelt names (config keys, plugins, parameters, stage
/// ids, ports, cameras, landmarks), shared by the host and plugins so every message
/// suggests the same way.

#include <string>
#include <vector>

#include "kinelab/sdk_export.hpp"

namespace kinelab {

/// The candidate closest to `word` by edit distance (case-insensitive; an adjacent
/// transposition counts as one edit), if it is close enough to be a likely typo
/// (distance <= max(1, length/3)); empty otherwise.
KINELAB_SDK_EXPORT std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

/// " (did you mean 'x'?)" or "".
KINELAB_SDK_EXPORT std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace kinelab
