#pragma once
// Which SIMD kernel triangulate_tracks uses for its dense case: internal to the toolkit
// (not installed, not on a plugin's include path). Exported from libkinelab_toolkit only so
// that the kernel tests (tests/dlt, which add sdk/src to their own include path) and the
// triangulation benchmark can check and compare every kernel.
#include <string_view>

#include "kinelab/toolkit_export.hpp"

namespace kinelab::dlt::detail {

/// The instruction set of the SIMD kernel that triangulate_tracks uses for its common case
/// (11-parameter cameras that all hold the output's landmarks in order): "avx512" (8 points
/// at a time), "avx2" or "baseline" (SSE2; 4 points). The widest the CPU supports, or a
/// narrower one named by the environment variable KINELAB_TRIANGULATION_KERNEL (auto,
/// avx512, avx2, baseline), for comparing them. Every kernel gives the same bits for a point
/// as triangulate_point. Throws DataError when that variable names no kernel (as does
/// triangulate_tracks).
KINELAB_TOOLKIT_EXPORT std::string_view triangulation_kernel();

}  // namespace kinelab::dlt::detail
