#pragma once
/// \file
/// The host's "did you mean" is the SDK's (<kinelab/suggest.hpp>), so plugins and host
/// suggest alike.

#include <kinelab/suggest.hpp>

namespace kinelab::host {

using kinelab::closest_match;
using kinelab::did_you_mean;

}  // namespace kinelab::host
