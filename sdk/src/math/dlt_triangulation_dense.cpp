// The dense-layout triangulation kernel (see dlt_triangulation_dense.hpp): the common case of
// triangulate_tracks — every camera an 11-parameter one, every camera's landmarks in the
// output's order — as one stream of points, W at a time in SIMD registers.
//
// Why it is fast: the camera count is a template argument for 2, 3 and 4 cameras, so the
// per-camera loops unroll and every quantity of a block stays in a register (the general
// kernel keeps its block in memory); the (u, v) pairs of W consecutive points are two
// contiguous vector loads and one de-interleaving shuffle per coordinate instead of 2W scalar
// loads; square roots, the interleaved X Y Z stores and the camera counts are vector
// instructions too; and with AVX-512 a block is W = 8 points (AVX2 and the baseline: 4).
// The kernel's body (dlt_triangulation_dense_kernel.inc) is compiled once per instruction
// set, inside a `#pragma GCC target` region, and the widest the CPU has is picked at run time.
//
// Why it gives the general kernel's bits: the arithmetic is solve_block()'s, operation for
// operation and in the same order (the two DLT equations per camera, the 3x3 normal
// equations, the adjugate solve, the RMS residual), every operation is a correctly rounded
// IEEE one, and no target here enables FMA, so nothing can be contracted. A point's result
// depends on that point alone, whatever its lane or block width. Points outside the common
// case (too few cameras, an unsolvable system, a residual above max_residual_px) go to the
// general kernel (triangulate_observed) one by one.
#include "dlt_triangulation_dense.hpp"
#include "triangulation_kernel.hpp"

#include <immintrin.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>

#include "kinelab/error.hpp"

namespace kinelab::dlt::detail {
namespace {

/// Point p by the general kernel (triangulate_observed), stored into the job's output.
void general_point(const DenseJob& job, Eigen::Index p) {
  double uv[2 * kMaxTriangulationCameras];
  for (int c = 0; c < job.ncam; ++c) {
    uv[2 * c] = job.uv[c][2 * p];
    uv[2 * c + 1] = job.uv[c][2 * p + 1];
  }
  const TriangulationResult r = triangulate_observed(job.cams, job.weights, job.ncam, uv, *job.options);
  job.xyz[3 * p] = r.xyz[0];
  job.xyz[3 * p + 1] = r.xyz[1];
  job.xyz[3 * p + 2] = r.xyz[2];
  job.residual[p] = r.residual_px;
  job.used[p] = static_cast<std::uint8_t>(r.cameras_used);
}

}  // namespace

// ---------------------------------------------------------------- AVX-512: 8 lanes
#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq")
namespace avx512 {
namespace {

// Two-vector shuffle with constant indices: GCC's __builtin_shuffle (as written before), or
// clang's __builtin_shufflevector (the libFuzzer build, scripts/fuzz).
#ifndef KINELAB_SHUFFLE
#if defined(__clang__)
#define KINELAB_SHUFFLE(a, b, ...) __builtin_shufflevector(a, b, __VA_ARGS__)
#else
#define KINELAB_SHUFFLE(a, b, ...) __builtin_shuffle(a, b, M{__VA_ARGS__})
#endif
#endif
typedef double V __attribute__((vector_size(8 * sizeof(double))));
typedef long long M __attribute__((vector_size(8 * sizeof(long long))));
constexpr int kWidth = 8;

inline void load_pairs(const double* src, V& u, V& v) {
  V a, b;
  std::memcpy(&a, src, sizeof a);
  std::memcpy(&b, src + kWidth, sizeof b);
  u = KINELAB_SHUFFLE(a, b, 0, 2, 4, 6, 8, 10, 12, 14);
  v = KINELAB_SHUFFLE(a, b, 1, 3, 5, 7, 9, 11, 13, 15);
}
// The maskz forms: GCC 12's unmasked ones read an "undefined" register it then warns about.
inline void sqrt_lanes(const V& x, V& r) { r = reinterpret_cast<V>(_mm512_maskz_sqrt_pd(0xFF, reinterpret_cast<__m512d>(x))); }
inline bool all_set(const M& m) { return _mm512_movepi64_mask(reinterpret_cast<__m512i>(m)) == 0xFF; }
inline bool stream_aligned(const double* p) { return reinterpret_cast<std::uintptr_t>(p) % 64 == 0; }
template <bool kStream>
inline void put(double* dst, const V& v) {
  if constexpr (kStream) {
    _mm512_stream_pd(dst, reinterpret_cast<__m512d>(v));
  } else {
    std::memcpy(dst, &v, sizeof v);
  }
}
template <bool kStream>
inline void store_xyz(double* dst, const V& x, const V& y, const V& z) {
  // x0 y0 z0 x1 y1 z1 x2 y2 | z2 x3 y3 z3 x4 y4 z4 x5 | y5 z5 x6 y6 z6 x7 y7 z7
  const V a = KINELAB_SHUFFLE(KINELAB_SHUFFLE(x, y, 0, 8, 0, 1, 9, 0, 2, 10), z, 0, 1, 8, 3, 4, 9, 6, 7);
  const V b = KINELAB_SHUFFLE(KINELAB_SHUFFLE(x, y, 0, 3, 11, 0, 4, 12, 0, 5), z, 10, 1, 2, 11, 4, 5, 12, 7);
  const V c = KINELAB_SHUFFLE(KINELAB_SHUFFLE(x, y, 13, 0, 6, 14, 0, 7, 15, 0), z, 0, 13, 2, 3, 14, 5, 6, 15);
  put<kStream>(dst, a);
  put<kStream>(dst + kWidth, b);
  put<kStream>(dst + 2 * kWidth, c);
}
inline void stream_fence() { _mm_sfence(); }
inline void store_counts(std::uint8_t* dst, const V& count) {
  const __m128i bytes = _mm512_maskz_cvtepi64_epi8(0xFF, _mm512_cvttpd_epi64(reinterpret_cast<__m512d>(count)));
  _mm_storel_epi64(reinterpret_cast<__m128i*>(dst), bytes);
}

#include "dlt_triangulation_dense_kernel.inc"

}  // namespace
}  // namespace avx512
#pragma GCC pop_options

// ---------------------------------------------------------------- AVX2: 4 lanes
#pragma GCC push_options
#pragma GCC target("avx2")
namespace avx2 {
namespace {

typedef double V __attribute__((vector_size(4 * sizeof(double))));
typedef long long M __attribute__((vector_size(4 * sizeof(long long))));
constexpr int kWidth = 4;

inline void load_pairs(const double* src, V& u, V& v) {
  V a, b;
  std::memcpy(&a, src, sizeof a);
  std::memcpy(&b, src + kWidth, sizeof b);
  u = KINELAB_SHUFFLE(a, b, 0, 2, 4, 6);
  v = KINELAB_SHUFFLE(a, b, 1, 3, 5, 7);
}
inline void sqrt_lanes(const V& x, V& r) { r = reinterpret_cast<V>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(x))); }
inline bool all_set(const M& m) { return _mm256_movemask_pd(reinterpret_cast<__m256d>(m)) == 0xF; }
inline bool stream_aligned(const double* p) { return reinterpret_cast<std::uintptr_t>(p) % 32 == 0; }
template <bool kStream>
inline void put(double* dst, const V& v) {
  if constexpr (kStream) {
    _mm256_stream_pd(dst, reinterpret_cast<__m256d>(v));
  } else {
    std::memcpy(dst, &v, sizeof v);
  }
}
template <bool kStream>
inline void store_xyz(double* dst, const V& x, const V& y, const V& z) {
  // x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3
  const V a = KINELAB_SHUFFLE(KINELAB_SHUFFLE(x, y, 0, 4, 0, 1), z, 0, 1, 4, 3);
  const V b = KINELAB_SHUFFLE(KINELAB_SHUFFLE(x, y, 5, 0, 2, 6), z, 0, 5, 2, 3);
  const V c = KINELAB_SHUFFLE(KINELAB_SHUFFLE(x, y, 0, 3, 7, 0), z, 6, 1, 2, 7);
  put<kStream>(dst, a);
  put<kStream>(dst + kWidth, b);
  put<kStream>(dst + 2 * kWidth, c);
}
inline void stream_fence() { _mm_sfence(); }
inline void store_counts(std::uint8_t* dst, const V& count) {
  const __m128i n32 = _mm256_cvttpd_epi32(reinterpret_cast<__m256d>(count));
  const __m128i n8 = _mm_packus_epi16(_mm_packus_epi32(n32, n32), n32);
  const int four = _mm_cvtsi128_si32(n8);
  std::memcpy(dst, &four, sizeof four);
}

#include "dlt_triangulation_dense_kernel.inc"

}  // namespace
}  // namespace avx2
#pragma GCC pop_options

// ---------------------------------------------------------------- baseline (SSE2): 4 lanes
namespace baseline {
namespace {

typedef double V __attribute__((vector_size(4 * sizeof(double))));
typedef long long M __attribute__((vector_size(4 * sizeof(long long))));
constexpr int kWidth = 4;

inline void load_pairs(const double* src, V& u, V& v) {
  for (int i = 0; i < kWidth; ++i) {
    u[i] = src[2 * i];
    v[i] = src[2 * i + 1];
  }
}
inline void sqrt_lanes(const V& x, V& r) {
  for (int i = 0; i < kWidth; ++i) r[i] = __builtin_sqrt(x[i]);
}
inline bool all_set(const M& m) {
  bool all = true;
  for (int i = 0; i < kWidth; ++i) all = all && m[i] != 0;
  return all;
}
inline bool stream_aligned(const double*) { return false; }  // no non-temporal stores
template <bool kStream>
inline void store_xyz(double* dst, const V& x, const V& y, const V& z) {
  for (int i = 0; i < kWidth; ++i) {
    dst[3 * i] = x[i];
    dst[3 * i + 1] = y[i];
    dst[3 * i + 2] = z[i];
  }
}
inline void store_counts(std::uint8_t* dst, const V& count) {
  for (int i = 0; i < kWidth; ++i) dst[i] = static_cast<std::uint8_t>(count[i]);
}
inline void stream_fence() {}

#include "dlt_triangulation_dense_kernel.inc"

}  // namespace
}  // namespace baseline

namespace {

using DenseKernel = void (*)(const DenseJob&, Eigen::Index, Eigen::Index);

struct KernelChoice {
  DenseKernel kernel = baseline::dense_points;
  std::string_view name = "baseline";
  std::string error;  // a KINELAB_TRIANGULATION_KERNEL the SDK does not know
};

/// The widest kernel the CPU has, or a narrower one named by KINELAB_TRIANGULATION_KERNEL.
KernelChoice choose_kernel() {
  __builtin_cpu_init();
  // __builtin_cpu_supports also checks that the OS saves the wider registers (XGETBV).
  const bool has_avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
  const bool has_avx2 = __builtin_cpu_supports("avx2");
  int limit = 2;  // 2 avx512, 1 avx2, 0 baseline
  KernelChoice choice;
  if (const char* env = std::getenv("KINELAB_TRIANGULATION_KERNEL"); env && *env) {
    const std::string_view want(env);
    if (want == "baseline") limit = 0;
    else if (want == "avx2") limit = 1;
    else if (want != "avx512" && want != "auto")
      choice.error = "KINELAB_TRIANGULATION_KERNEL=" + std::string(want) +
                     " is not a triangulation kernel; use auto, avx512, avx2 or baseline (or unset it)";
  }
  if (limit >= 2 && has_avx512) {
    choice.kernel = avx512::dense_points;
    choice.name = "avx512";
  } else if (limit >= 1 && has_avx2) {
    choice.kernel = avx2::dense_points;
    choice.name = "avx2";
  }
  return choice;
}

const KernelChoice& kernel_choice() {
  static const KernelChoice choice = choose_kernel();
  return choice;
}

}  // namespace

void triangulate_dense(const DenseJob& job, Eigen::Index p0, Eigen::Index p1) { kernel_choice().kernel(job, p0, p1); }

std::string_view triangulation_kernel() {
  const auto& choice = kernel_choice();
  if (!choice.error.empty()) throw DataError(choice.error);
  return choice.name;
}

}  // namespace kinelab::dlt::detail
