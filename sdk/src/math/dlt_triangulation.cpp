// Multi-camera DLT triangulation (Abdel-Aziz & Karara 1971): per point, the two linear equations of every
// camera that sees it, solved by weighted least squares through the 3x3 normal equations;
// RMS reprojection residual; dropping the worst camera while the residual is too large.
//
// Layout for speed: points are processed in blocks of kLanes = 4 (consecutive landmarks of
// one frame) in structure-of-arrays form, each quantity a 4-lane vector (GCC vector
// extension), so the normal equations, the 3x3 solve, the projections, divisions and
// residuals of four points run together in SIMD registers; the block solver is compiled for
// AVX2 and for the baseline and picked at run time. A camera that does not see a lane's
// point takes part with weight 0 and coordinate 0, which adds exact zeros: the result is
// bit for bit that of the point alone (triangulate_point runs the same code on one lane).
// The rare points whose residual calls for dropping a camera continue in a scalar loop.
// Fixed-size storage only: nothing is allocated per point.
//
// This general kernel serves any layout and lens terms. The common case (11-parameter
// cameras that all hold the output's landmarks in order) goes to the dense kernel in
// dlt_triangulation_dense.cpp, which runs this arithmetic on one stream of points, 8 at a time
// with AVX-512, and hands back to triangulate_observed() the points it cannot finish.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "dlt_lens_inline.hpp"
#include "dlt_triangulation_dense.hpp"
#include "triangulation_kernel.hpp"
#include "kinelab/error.hpp"
#include "kinelab/math/dlt.hpp"

namespace kinelab::dlt {
namespace {

constexpr int kMax = kMaxTriangulationCameras;
constexpr int kLanes = 4;  // points per block in triangulate_tracks
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Upper triangle of AᵀWA and AᵀWb of one point.
struct Normal {
  double a = 0, b = 0, c = 0, d = 0, e = 0, f = 0;  // [a b c; b d e; c e f]
  double r0 = 0, r1 = 0, r2 = 0;
};

/// One camera's observation of one point and its two equations (for the drop loop).
struct Observation {
  double uo, vo;     // observed pixel
  double au[3], bu;  // (L1 − u L9, L2 − u L10, L3 − u L11) · X = u − L4, u lens-corrected
  double av[3], bv;  // (L5 − v L9, L6 − v L10, L7 − v L11) · X = v − L8
  double w;          // weight
  int cam;           // camera index
};

/// The adjugate solution of the SPD 3x3 system; false when det < 1e-12 · a d f (Hadamard's
/// bound): the rays are (nearly) parallel and the point is not determined.
inline bool solve3(double a, double b, double c, double d, double e, double f, double r0, double r1, double r2,
                   double& x, double& y, double& z) {
  const double c11 = d * f - e * e;
  const double c12 = c * e - b * f;
  const double c13 = b * e - c * d;
  const double det = a * c11 + b * c12 + c * c13;
  const double c22 = a * f - c * c;
  const double c23 = b * c - a * e;
  const double c33 = a * d - b * b;
  const double inv = 1.0 / det;
  x = (c11 * r0 + c12 * r1 + c13 * r2) * inv;
  y = (c12 * r0 + c22 * r1 + c23 * r2) * inv;
  z = (c13 * r0 + c23 * r1 + c33 * r2) * inv;
  return det > 1e-12 * a * d * f;
}

inline bool solve(const Normal& n, double x[3]) {
  return solve3(n.a, n.b, n.c, n.d, n.e, n.f, n.r0, n.r1, n.r2, x[0], x[1], x[2]);
}

/// Squared distance between observed (uo, vo) and the projection (with lens terms) of x;
/// infinity when x is in the camera's focal plane.
inline double squared_residual(const TriangulationCamera& cam, double uo, double vo, double x, double y, double z) {
  const Coefficients& L = cam.dlt;
  const double w = L[8] * x + L[9] * y + L[10] * z + 1.0;
  const double inv = 1.0 / w;
  double u = (L[0] * x + L[1] * y + L[2] * z + L[3]) * inv;
  double v = (L[4] * x + L[5] * y + L[6] * z + L[7]) * inv;
  if (cam.lens.active) detail::distort_inline(cam.lens, u, v, u, v);
  const double du = u - uo, dv = v - vo;
  return w == 0.0 ? kInf : du * du + dv * dv;
}

/// Adds (sign = 1) or removes (sign = −1) an observation's equations.
inline void accumulate(Normal& n, const Observation& o, double sign) {
  const double w = sign * o.w;
  const double* p = o.au;
  const double* q = o.av;
  n.a += w * (p[0] * p[0] + q[0] * q[0]);
  n.b += w * (p[0] * p[1] + q[0] * q[1]);
  n.c += w * (p[0] * p[2] + q[0] * q[2]);
  n.d += w * (p[1] * p[1] + q[1] * q[1]);
  n.e += w * (p[1] * p[2] + q[1] * q[2]);
  n.f += w * (p[2] * p[2] + q[2] * q[2]);
  n.r0 += w * (p[0] * o.bu + q[0] * o.bv);
  n.r1 += w * (p[1] * o.bu + q[1] * o.bv);
  n.r2 += w * (p[2] * o.bu + q[2] * o.bv);
}

/// Four doubles, one per lane (GCC vector extension: 2 SSE2 or 1 AVX register).
typedef double Lanes __attribute__((vector_size(4 * sizeof(double))));
typedef long long LaneMask __attribute__((vector_size(4 * sizeof(long long))));
static_assert(kLanes == 4, "Lanes holds kLanes doubles");

/// A block of kLanes points in structure-of-arrays form.
struct Block {
  Lanes uo[kMax], vo[kMax];  // observed pixels (0 where not seen)
  Lanes ui[kMax], vi[kMax];  // lens-corrected pixels (0 where not seen)
  Lanes seen[kMax];          // 1 where camera c sees the lane's point, else 0
  Lanes count;               // cameras that see the lane's point
  Lanes x, y, z, rms, ok;    // solution, RMS residual, 1 where the system was solvable
};

/// Sets camera c's observations (u[i], v[i]; NaN = not seen) of the four lanes: whole
/// vectors at once (written as vectors, they are read back without store-forwarding stalls),
/// lens-corrected for a 16-parameter camera (ui, vi; the others use uo, vo).
inline __attribute__((always_inline)) void observe(Block& k, const TriangulationCamera& cam, int c, double u0,
                                                   double u1, double u2, double u3, double v0, double v1, double v2,
                                                   double v3) {
  const Lanes zero = {0.0, 0.0, 0.0, 0.0}, one = {1.0, 1.0, 1.0, 1.0};
  const Lanes u = {u0, u1, u2, u3}, v = {v0, v1, v2, v3};
  LaneMask seen = (u == u) & (v == v);  // false for NaN
  if (cam.lens.active) {
    Lanes ui = zero, vi = zero;
    for (int i = 0; i < kLanes; ++i) {
      double a = 0.0, b = 0.0;
      if (seen[i] && detail::undistort_inline(cam.lens, u[i], v[i], a, b)) {
        ui[i] = a;
        vi[i] = b;
      } else {
        seen[i] = 0;
      }
    }
    k.ui[c] = ui;
    k.vi[c] = vi;
  }
  k.seen[c] = seen ? one : zero;
  k.uo[c] = seen ? u : zero;
  k.vo[c] = seen ? v : zero;
}

/// Normal equations, solution and RMS residual of every lane (observations already set).
/// Inlined into functions compiled for AVX2 and for the baseline; both give the same bits
/// (no FMA contraction is possible without the fma target, and every operation is
/// correctly rounded in both).
inline __attribute__((always_inline)) void solve_block(const TriangulationCamera* cams, const double* weights, int ncam,
                                                       Block& k) {
  const Lanes zero = {0.0, 0.0, 0.0, 0.0};
  Lanes na = zero, nb = zero, nc = zero, nd = zero, ne = zero, nf = zero, r0 = zero, r1 = zero, r2 = zero;
  Lanes count = zero;
  for (int c = 0; c < ncam; ++c) {
    const Coefficients& L = cams[c].dlt;
    const Lanes w = k.seen[c] * weights[c];  // 0 for a camera that does not see the point
    const bool lens = cams[c].lens.active;
    const Lanes u = lens ? k.ui[c] : k.uo[c], v = lens ? k.vi[c] : k.vo[c];
    count += k.seen[c];
    const Lanes p0 = L[0] - u * L[8], p1 = L[1] - u * L[9], p2 = L[2] - u * L[10], bu = u - L[3];
    const Lanes q0 = L[4] - v * L[8], q1 = L[5] - v * L[9], q2 = L[6] - v * L[10], bv = v - L[7];
    na += w * (p0 * p0 + q0 * q0);
    nb += w * (p0 * p1 + q0 * q1);
    nc += w * (p0 * p2 + q0 * q2);
    nd += w * (p1 * p1 + q1 * q1);
    ne += w * (p1 * p2 + q1 * q2);
    nf += w * (p2 * p2 + q2 * q2);
    r0 += w * (p0 * bu + q0 * bv);
    r1 += w * (p1 * bu + q1 * bv);
    r2 += w * (p2 * bu + q2 * bv);
  }
  // The adjugate solution (as solve3()); solvable when det > 1e-12 · a d f (Hadamard's bound).
  const Lanes c11 = nd * nf - ne * ne, c12 = nc * ne - nb * nf, c13 = nb * ne - nc * nd;
  const Lanes det = na * c11 + nb * c12 + nc * c13;
  const Lanes c22 = na * nf - nc * nc, c23 = nb * nc - na * ne, c33 = na * nd - nb * nb;
  const Lanes inv = 1.0 / det;
  k.x = (c11 * r0 + c12 * r1 + c13 * r2) * inv;
  k.y = (c12 * r0 + c22 * r1 + c23 * r2) * inv;
  k.z = (c13 * r0 + c23 * r1 + c33 * r2) * inv;
  const LaneMask solvable = det > 1e-12 * na * nd * nf;
  k.ok = solvable ? Lanes{1.0, 1.0, 1.0, 1.0} : zero;
  Lanes sum = zero;
  const Lanes inf = {kInf, kInf, kInf, kInf};
  for (int c = 0; c < ncam; ++c) {
    const TriangulationCamera& cam = cams[c];
    const Coefficients& L = cam.dlt;
    if (!cam.lens.active) {  // squared_residual() without lens terms, for the four lanes at once
      const Lanes w = L[8] * k.x + L[9] * k.y + L[10] * k.z + 1.0;
      const Lanes winv = 1.0 / w;
      const Lanes du = (L[0] * k.x + L[1] * k.y + L[2] * k.z + L[3]) * winv - k.uo[c];
      const Lanes dv = (L[4] * k.x + L[5] * k.y + L[6] * k.z + L[7]) * winv - k.vo[c];
      const Lanes e2 = w == 0.0 ? inf : du * du + dv * dv;
      sum += k.seen[c] != 0.0 ? e2 : zero;
    } else {
      for (int i = 0; i < kLanes; ++i)
        if (k.seen[c][i] != 0.0) sum[i] += squared_residual(cam, k.uo[c][i], k.vo[c][i], k.x[i], k.y[i], k.z[i]);
    }
  }
  k.count = count;
  const Lanes mean = sum / count;
  for (int i = 0; i < kLanes; ++i) k.rms[i] = std::sqrt(mean[i]);
}

/// Lane `i` of a solved block as a result, dropping cameras when its residual calls for it.
TriangulationResult finish_lane(const TriangulationCamera* cams, const double* weights, int ncam, const Block& k, int i,
                                const TriangulationOptions& opt) {
  TriangulationResult res;
  const int floor_cameras = std::max(opt.min_cameras, 2);
  int count = static_cast<int>(k.count[i]);
  if (count < floor_cameras || k.ok[i] == 0.0) return res;
  double x[3] = {k.x[i], k.y[i], k.z[i]};
  double rms = k.rms[i];
  Observation obs[kMax];
  bool active[kMax];
  int m = 0;
  if (rms > opt.max_residual_px && count >= 3 && count - 1 >= floor_cameras) {
    for (int c = 0; c < ncam; ++c) {
      if (k.seen[c][i] == 0.0) continue;
      const Coefficients& L = cams[c].dlt;
      const bool lens = cams[c].lens.active;
      const double u = lens ? k.ui[c][i] : k.uo[c][i], v = lens ? k.vi[c][i] : k.vo[c][i];
      Observation& o = obs[m];
      o.uo = k.uo[c][i];
      o.vo = k.vo[c][i];
      o.au[0] = L[0] - u * L[8];
      o.au[1] = L[1] - u * L[9];
      o.au[2] = L[2] - u * L[10];
      o.bu = u - L[3];
      o.av[0] = L[4] - v * L[8];
      o.av[1] = L[5] - v * L[9];
      o.av[2] = L[6] - v * L[10];
      o.bv = v - L[7];
      o.w = weights[c];
      o.cam = c;
      active[m++] = true;
    }
    // The lane's normal equations, summed in the order and with the operations of
    // solve_block() (a camera that does not see the point adds exact zeros there): the same bits.
    Normal n;
    for (int j = 0; j < m; ++j) accumulate(n, obs[j], 1.0);
    while (rms > opt.max_residual_px && count >= 3 && count - 1 >= floor_cameras) {
      // Leave each camera out in turn; drop the one whose absence leaves the smallest residual.
      int best = -1;
      double best_rms = kInf;
      double best_x[3] = {0, 0, 0};
      for (int j = 0; j < m; ++j) {
        if (!active[j]) continue;
        Normal nj = n;
        accumulate(nj, obs[j], -1.0);
        double xj[3];
        if (!solve(nj, xj)) continue;
        double s = 0.0;
        for (int q = 0; q < m; ++q)
          if (active[q] && q != j) s += squared_residual(cams[obs[q].cam], obs[q].uo, obs[q].vo, xj[0], xj[1], xj[2]);
        const double r = std::sqrt(s / (count - 1));
        if (r < best_rms) {
          best_rms = r;
          best = j;
          std::copy(xj, xj + 3, best_x);
        }
      }
      if (best < 0) break;
      active[best] = false;
      accumulate(n, obs[best], -1.0);
      --count;
      std::copy(best_x, best_x + 3, x);
      rms = best_rms;
    }
  }
  if (!(rms <= opt.max_residual_px)) return res;  // also NaN
  res.xyz = Eigen::Vector3d(x[0], x[1], x[2]);
  res.residual_px = rms;
  res.cameras_used = count;
  if (m == 0) {
    for (int c = 0; c < ncam; ++c)
      if (k.seen[c][i] != 0.0) res.camera_mask |= std::uint64_t{1} << c;
  } else {
    for (int j = 0; j < m; ++j)
      if (active[j]) res.camera_mask |= std::uint64_t{1} << obs[j].cam;
  }
  return res;
}

/// Everything triangulate_rows() needs about one triangulate_tracks() call.
struct RowsJob {
  int ncam;
  const TriangulationCamera* cams;
  const double* w;
  const double* const* base;
  const Eigen::Index* stride;
  const Eigen::Index* const* column;
  Eigen::Index landmarks;
  double* xyz;
  double* residual;
  std::uint8_t* used;
  const TriangulationOptions* options;
  int floor_cameras;
};

/// Frames [f0, f1) of a triangulate_tracks() call, block by block. Compiled for AVX2 and for
/// the baseline (picked at run time), with the block solver inlined.
__attribute__((target_clones("avx2", "default"))) void triangulate_rows(const RowsJob& job, Eigen::Index f0,
                                                                        Eigen::Index f1) {
  const int ncam = job.ncam;
  const TriangulationCamera* cams = job.cams;
  const double* w = job.w;
  const Eigen::Index landmarks = job.landmarks;
  const int floor_cameras = job.floor_cameras;
  double* xyz = job.xyz;
  double* residual = job.residual;
  std::uint8_t* used = job.used;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  Block k;
  for (Eigen::Index f = f0; f < f1; ++f) {
    for (Eigen::Index l0 = 0; l0 < landmarks; l0 += kLanes) {
      for (int c = 0; c < ncam; ++c) {
        const double* row = job.base[c] + f * job.stride[c];
        const Eigen::Index* col = job.column[c] + l0;
        if (l0 + kLanes <= landmarks && col[0] >= 0 && col[1] >= 0 && col[2] >= 0 && col[3] >= 0) {
          observe(k, cams[c], c, row[col[0]], row[col[1]], row[col[2]], row[col[3]], row[col[0] + 1], row[col[1] + 1],
                  row[col[2] + 1], row[col[3] + 1]);
        } else {  // the last, partial block, or landmarks this camera lacks
          double u[kLanes], v[kLanes];
          for (int i = 0; i < kLanes; ++i) {
            const Eigen::Index ci = l0 + i < landmarks ? col[i] : -1;
            u[i] = ci < 0 ? kNaN : row[ci];
            v[i] = ci < 0 ? kNaN : row[ci + 1];
          }
          observe(k, cams[c], c, u[0], u[1], u[2], u[3], v[0], v[1], v[2], v[3]);
        }
      }
      solve_block(cams, w, ncam, k);
      for (int i = 0; i < kLanes && l0 + i < landmarks; ++i) {
        const Eigen::Index p = f * landmarks + l0 + i;
        if (k.count[i] >= floor_cameras && k.ok[i] != 0.0 && k.rms[i] <= job.options->max_residual_px) {
          // The common case, as finish_lane() would give it, without building a result.
          xyz[3 * p] = k.x[i];
          xyz[3 * p + 1] = k.y[i];
          xyz[3 * p + 2] = k.z[i];
          residual[p] = k.rms[i];
          used[p] = static_cast<std::uint8_t>(k.count[i]);
          continue;
        }
        const TriangulationResult r = finish_lane(cams, w, ncam, k, i, *job.options);
        xyz[3 * p] = r.xyz[0];
        xyz[3 * p + 1] = r.xyz[1];
        xyz[3 * p + 2] = r.xyz[2];
        residual[p] = r.residual_px;
        used[p] = static_cast<std::uint8_t>(r.cameras_used);
      }
    }
  }
}

/// triangulate_point's block: lane 0 holds the point, the other lanes see nothing. The same
/// code as triangulate_rows(), so the same bits.
__attribute__((target_clones("avx2", "default"))) void solve_single(const TriangulationCamera* cams, const double* w,
                                                                    int ncam, const double* uv, Block& k) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (int c = 0; c < ncam; ++c) observe(k, cams[c], c, uv[2 * c], kNaN, kNaN, kNaN, uv[2 * c + 1], kNaN, kNaN, kNaN);
  solve_block(cams, w, ncam, k);
}

void check_options(const TriangulationOptions& opt) {
  if (opt.min_cameras < 2)
    throw DataError("triangulation needs min_cameras >= 2, got " + std::to_string(opt.min_cameras));
  if (!(opt.max_residual_px >= 0.0)) throw DataError("triangulation needs max_residual_px >= 0");
}

void check_camera_count(std::size_t n) {
  if (n > static_cast<std::size_t>(kMax))
    throw DataError(std::to_string(n) + " cameras, but triangulation takes at most " + std::to_string(kMax) +
                    "; reconstruct with fewer cameras");
}

void check_weights(std::span<const double> weights, std::size_t cameras, const char* where) {
  if (!weights.empty() && weights.size() != cameras)
    throw DataError(std::string(where) + ": " + std::to_string(weights.size()) + " weights for " +
                    std::to_string(cameras) + " cameras");
  for (double w : weights)
    if (!(w > 0.0) || !std::isfinite(w))
      throw DataError(std::string(where) + ": camera weights must be positive and finite");
}

/// True when every camera is an 11-parameter one and holds the output's landmarks in order
/// with nothing in between (u of landmark l at column 2l, rows of 2 · landmarks doubles): the
/// points then form one stream for the dense kernel.
bool dense_layout(std::span<const TriangulationCamera> cameras, std::span<const TrackView> tracks,
                  Eigen::Index landmarks) {
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    if (cameras[c].lens.active || tracks[c].row_stride != 2 * landmarks) return false;
    for (Eigen::Index l = 0; l < landmarks; ++l)
      if (tracks[c].u_column[static_cast<std::size_t>(l)] != 2 * l) return false;
  }
  return true;
}

/// Runs work(b, e) over [0, n) split into at most `threads` chunks whose starts are multiples
/// of `align`, with at least ~1e4 points per thread (`points_per_item` points per item) to pay
/// for starting it; the calling thread takes the first chunk.
template <class Work>
void split_work(Eigen::Index n, Eigen::Index align, unsigned threads, const Work& work,
                Eigen::Index points_per_item = 1) {
  const auto max_useful = static_cast<unsigned>(std::max<Eigen::Index>(1, n * points_per_item / 10000));
  const unsigned n_threads =
      std::max(1u, std::min({threads, max_useful, static_cast<unsigned>(std::max<Eigen::Index>(n / align, 1))}));
  if (n_threads == 1) {
    work(0, n);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(n_threads - 1);
  const Eigen::Index chunk = ((n + n_threads - 1) / n_threads + align - 1) / align * align;
  for (unsigned t = 1; t < n_threads; ++t) {
    const Eigen::Index b = std::min(n, chunk * t), e = std::min(n, chunk * (t + 1));
    if (b >= e) break;
    try {
      pool.emplace_back(work, b, e);
    } catch (const std::system_error&) {
      work(b, e);  // no thread available: do this chunk here
    }
  }
  work(0, std::min(n, chunk));
  for (auto& th : pool) th.join();
}

}  // namespace

TriangulationCamera make_triangulation_camera(const CameraCalibration& camera) {
  TriangulationCamera t;
  t.dlt = camera.dlt;
  t.lens = make_lens_model(camera);
  return t;
}

TriangulationResult triangulate_point(std::span<const TriangulationCamera> cameras, std::span<const double> uv_px,
                                      std::span<const double> weights, const TriangulationOptions& options) {
  check_options(options);
  check_camera_count(cameras.size());
  if (uv_px.size() != 2 * cameras.size())
    throw DataError("triangulate_point: " + std::to_string(uv_px.size()) + " image coordinates for " +
                    std::to_string(cameras.size()) + " cameras (2 per camera expected)");
  check_weights(weights, cameras.size(), "triangulate_point");
  const int ncam = static_cast<int>(cameras.size());
  double w[kMax];
  for (int c = 0; c < ncam; ++c) w[c] = weights.empty() ? 1.0 : weights[static_cast<std::size_t>(c)];
  return detail::triangulate_observed(cameras.data(), w, ncam, uv_px.data(), options);
}

TriangulationResult detail::triangulate_observed(const TriangulationCamera* cams, const double* weights, int ncam,
                                                 const double* uv, const TriangulationOptions& options) {
  // Lane 0 of a block whose other lanes see nothing: the same code, so the same bits, as
  // triangulate_tracks.
  Block k;
  solve_single(cams, weights, ncam, uv, k);
  return finish_lane(cams, weights, ncam, k, 0, options);
}

void triangulate_tracks(std::span<const TriangulationCamera> cameras, std::span<const TrackView> tracks,
                        std::span<const double> weights, const TriangulationOptions& options, unsigned threads,
                        Points3D& out) {
  check_options(options);
  check_camera_count(cameras.size());
  if (tracks.size() != cameras.size())
    throw DataError("triangulate_tracks: " + std::to_string(tracks.size()) + " track views for " +
                    std::to_string(cameras.size()) + " cameras");
  check_weights(weights, cameras.size(), "triangulate_tracks");
  const Eigen::Index frames = out.frames();
  const Eigen::Index landmarks = out.landmark_count();
  if (out.xyz_m.cols() != 3 * landmarks || out.residual_px.rows() != frames || out.residual_px.cols() != landmarks ||
      out.cameras_used.rows() != frames || out.cameras_used.cols() != landmarks)
    throw DataError("triangulate_tracks: the output is not sized; call Points3D::resize_missing first");
  for (const auto& t : tracks)
    if (static_cast<Eigen::Index>(t.u_column.size()) != landmarks)
      throw DataError("triangulate_tracks: a track view maps " + std::to_string(t.u_column.size()) +
                      " landmarks, the output has " + std::to_string(landmarks));

  const int ncam = static_cast<int>(cameras.size());
  const TriangulationCamera* cams = cameras.data();
  double w[kMax];
  const double* base[kMax];
  Eigen::Index stride[kMax];
  const Eigen::Index* column[kMax];
  for (int c = 0; c < ncam; ++c) {
    const auto& t = tracks[static_cast<std::size_t>(c)];
    w[c] = weights.empty() ? 1.0 : weights[static_cast<std::size_t>(c)];
    base[c] = t.uv_px;
    stride[c] = t.row_stride;
    column[c] = t.u_column.data();
  }
  double* xyz = out.xyz_m.data();
  double* residual = out.residual_px.data();
  std::uint8_t* used = out.cameras_used.data();
  const int floor_cameras = std::max(options.min_cameras, 2);

  if (dense_layout(cameras, tracks, landmarks)) {
    detail::triangulation_kernel();  // refuses an unknown KINELAB_TRIANGULATION_KERNEL before any thread starts
    // One stream of points; thread chunks are whole blocks of 8 (the widest kernel's).
    const detail::DenseJob job{ncam, cams, w, base, xyz, residual, used, &options};
    split_work(frames * landmarks, 8, threads, [&job](Eigen::Index p0, Eigen::Index p1) { detail::triangulate_dense(job, p0, p1); });
    return;
  }
  const RowsJob job{ncam, cams, w, base, stride, column, landmarks, xyz, residual, used, &options, floor_cameras};
  split_work(frames, 1, threads, [&job](Eigen::Index f0, Eigen::Index f1) { triangulate_rows(job, f0, f1); },
             std::max<Eigen::Index>(landmarks, 1));
}

Points3D triangulate_tracks(std::span<const TriangulationCamera> cameras, std::span<const TrackView> tracks,
                            std::span<const double> weights, const TriangulationOptions& options, unsigned threads,
                            std::vector<std::string> landmarks, Eigen::Index frames) {
  if (frames < 0) throw DataError("triangulate_tracks: " + std::to_string(frames) + " frames");
  Points3D out;
  out.landmarks = std::move(landmarks);
  // Sized, not filled: the triangulation below sets every cell (missing points included),
  // so a NaN fill first would only be written over.
  const Eigen::Index n = out.landmark_count();
  out.xyz_m.resize(frames, 3 * n);
  out.residual_px.resize(frames, n);
  out.cameras_used.resize(frames, n);
  triangulate_tracks(cameras, tracks, weights, options, threads, out);
  return out;
}

}  // namespace kinelab::dlt
