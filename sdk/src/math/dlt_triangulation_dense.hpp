#pragma once
// The dense-layout triangulation kernel (private to the SDK library; the public API is
// kinelab/math/dlt.hpp). Used by triangulate_tracks when every camera is an 11-parameter one
// and stores the output's landmarks in the output's order with nothing in between, so that
// point p = frame · landmarks + landmark has its (u, v) at uv[c][2p] in every camera and its
// results at xyz[3p], residual[p], used[p]: one flat stream of points.
#include <cstdint>

#include <Eigen/Core>

#include "kinelab/math/dlt.hpp"

namespace kinelab::dlt::detail {

/// Everything the dense kernel needs about one triangulate_tracks() call.
struct DenseJob {
  int ncam = 0;
  const TriangulationCamera* cams = nullptr;  ///< none with lens terms
  const double* weights = nullptr;            ///< one per camera
  const double* const* uv = nullptr;          ///< per camera: point p's u at uv[c][2p], v at uv[c][2p + 1]
  double* xyz = nullptr;                      ///< point p's X, Y, Z at xyz[3p..3p+2]
  double* residual = nullptr;                 ///< point p's RMS residual at residual[p]
  std::uint8_t* used = nullptr;               ///< point p's camera count at used[p]
  const TriangulationOptions* options = nullptr;
};

/// Points [p0, p1) of a dense job, with the arithmetic of the general kernel operation for
/// operation, so each point gets the same bits as from triangulate_point.
void triangulate_dense(const DenseJob& job, Eigen::Index p0, Eigen::Index p1);

/// One point by the general kernel (triangulate_point without its argument checks): `uv`
/// holds u, v per camera (NaN = not seen), `weights` one per camera. Defined in
/// dlt_triangulation.cpp; the dense kernel hands it the rare points that need more than the
/// common case (a camera to drop, an unsolvable system, too few cameras).
TriangulationResult triangulate_observed(const TriangulationCamera* cams, const double* weights, int ncam,
                                         const double* uv, const TriangulationOptions& options);

}  // namespace kinelab::dlt::detail
