#pragma once
/// \file
/// "Did you mean" suggestions for misspelt keys, plugin names, parameters and stage ids.

#include <string>
#include <vector>

namespace kinelab::host {

/// The candidate closest to `word` by edit distance (an adjacent transposition counts as
/// one edit), if it is close enough to be a likely
/// typo (distance <= max(1, length/3)); empty otherwise.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

/// " (did you mean 'x'?)" or "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace kinelab::host
