// The dense triangulation kernel's body, included by dlt_triangulation_dense.cpp once per
// instruction set, inside that set's `#pragma GCC target` region and namespace (the pattern of
// Highway and simdjson: every function here, template instances included, is compiled for
// that set only). The including code defines, for its set:
//   V, M            the lane vector of doubles and its comparison mask, kWidth lanes
//   load_pairs      the u (even) and v (odd) doubles of kWidth interleaved (u, v) pairs
//   sqrt_lanes      the lane-wise square root (correctly rounded, as std::sqrt)
//   all_set         whether every lane of a mask is set
//   store_xyz       kWidth points' X, Y, Z, interleaved, to 3 · kWidth doubles; with
//                   the template argument true by non-temporal stores (dst aligned to
//                   stream_aligned), which skip reading the destination into the cache
//   stream_aligned  whether an address suits those stores (never, in a set without them)
//   stream_fence    orders the non-temporal stores before what follows
//   store_counts    kWidth camera counts (small integers in doubles) to kWidth bytes
// (All take vectors by reference: the baseline's 4-lane vectors are wider than SSE2
// registers, and passing them by value would draw -Wpsabi.) No include guard: it is meant to
// be included several times.

/// Points [p0, p1) with NC cameras (NC = 0: the camera count of the job, at most
/// kMaxTriangulationCameras). The arithmetic is solve_block()'s in dlt_triangulation.cpp.
template <int NC, bool kStream>
inline __attribute__((always_inline)) void dense_range(const DenseJob& job, Eigen::Index p0, Eigen::Index p1) {
  constexpr int kSlots = NC > 0 ? NC : kMaxTriangulationCameras;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int ncam = NC > 0 ? NC : job.ncam;
  const TriangulationCamera* cams = job.cams;
  const double* weights = job.weights;
  const TriangulationOptions& options = *job.options;
  const double floor_cameras = options.min_cameras > 2 ? options.min_cameras : 2;
  const double max_residual_px = options.max_residual_px;
  const V zero = {};
  const V one = zero + 1.0;
  const V inf = zero + kInf;

  Eigen::Index p = p0;
  for (; p + kWidth <= p1; p += kWidth) {
    V uo[kSlots], vo[kSlots], seen[kSlots];
    V na = zero, nb = zero, nc = zero, nd = zero, ne = zero, nf = zero, r0 = zero, r1 = zero, r2 = zero;
    V count = zero;
    for (int c = 0; c < ncam; ++c) {
      V u, v;
      load_pairs(job.uv[c] + 2 * p, u, v);
      const M s = (u == u) & (v == v);  // false for NaN: not seen
      seen[c] = s ? one : zero;
      uo[c] = s ? u : zero;
      vo[c] = s ? v : zero;
      // Camera c's two DLT equations (Abdel-Aziz & Karara 1971) into the normal equations, as solve_block().
      const Coefficients& L = cams[c].dlt;
      const V w = seen[c] * weights[c];
      count += seen[c];
      const V uc = uo[c], vc = vo[c];
      const V q0u = L[0] - uc * L[8], q1u = L[1] - uc * L[9], q2u = L[2] - uc * L[10], bu = uc - L[3];
      const V q0v = L[4] - vc * L[8], q1v = L[5] - vc * L[9], q2v = L[6] - vc * L[10], bv = vc - L[7];
      na += w * (q0u * q0u + q0v * q0v);
      nb += w * (q0u * q1u + q0v * q1v);
      nc += w * (q0u * q2u + q0v * q2v);
      nd += w * (q1u * q1u + q1v * q1v);
      ne += w * (q1u * q2u + q1v * q2v);
      nf += w * (q2u * q2u + q2v * q2v);
      r0 += w * (q0u * bu + q0v * bv);
      r1 += w * (q1u * bu + q1v * bv);
      r2 += w * (q2u * bu + q2v * bv);
    }
    // The adjugate solution, as solve_block().
    const V c11 = nd * nf - ne * ne, c12 = nc * ne - nb * nf, c13 = nb * ne - nc * nd;
    const V det = na * c11 + nb * c12 + nc * c13;
    const V c22 = na * nf - nc * nc, c23 = nb * nc - na * ne, c33 = na * nd - nb * nb;
    const V inv = 1.0 / det;
    const V x = (c11 * r0 + c12 * r1 + c13 * r2) * inv;
    const V y = (c12 * r0 + c22 * r1 + c23 * r2) * inv;
    const V z = (c13 * r0 + c23 * r1 + c33 * r2) * inv;
    const M solvable = det > 1e-12 * na * nd * nf;
    V sum = zero;
    for (int c = 0; c < ncam; ++c) {  // RMS reprojection residual, as solve_block()
      const Coefficients& L = cams[c].dlt;
      const V w = L[8] * x + L[9] * y + L[10] * z + 1.0;
      const V winv = 1.0 / w;
      const V du = (L[0] * x + L[1] * y + L[2] * z + L[3]) * winv - uo[c];
      const V dv = (L[4] * x + L[5] * y + L[6] * z + L[7]) * winv - vo[c];
      const V e2 = w == 0.0 ? inf : du * du + dv * dv;
      sum += seen[c] != 0.0 ? e2 : zero;
    }
    const V mean = sum / count;
    V rms;
    sqrt_lanes(mean, rms);
    const M good = (count >= floor_cameras) & solvable & (rms <= max_residual_px);
    store_xyz<kStream>(job.xyz + 3 * p, x, y, z);
    std::memcpy(job.residual + p, &rms, sizeof rms);
    store_counts(job.used + p, count);
    if (!all_set(good))  // the rare points outside the common case: the general kernel
      for (int i = 0; i < kWidth; ++i)
        if (!good[i]) general_point(job, p + i);
  }
  for (; p < p1; ++p) general_point(job, p);
}

/// Points [p0, p1) with NC cameras; long ranges write X Y Z by non-temporal stores: a long
/// capture's output is far larger than the caches, and it saves the memory traffic of
/// reading every destination line before writing it (a third of the kernel's traffic).
template <int NC>
inline __attribute__((always_inline)) void dense_cameras(const DenseJob& job, Eigen::Index p0, Eigen::Index p1) {
  constexpr Eigen::Index kStreamMin = Eigen::Index{1} << 16;  // 1.5 MB of X Y Z
  // Up to kWidth - 1 points first, so that the blocks' X Y Z start on an aligned address
  // (3 · 8 bytes per point: one of any kWidth consecutive points does, given 8-byte alignment).
  Eigen::Index q = p0;
  while (q < p0 + kWidth && !stream_aligned(job.xyz + 3 * q)) ++q;
  if (p1 - p0 < kStreamMin || q == p0 + kWidth) {  // short, or no non-temporal stores here
    dense_range<NC, false>(job, p0, p1);
    return;
  }
  dense_range<NC, false>(job, p0, q);
  dense_range<NC, true>(job, q, p1);
  stream_fence();
}

/// Points [p0, p1) of `job`, with the camera count unrolled for 2, 3 and 4 cameras.
void dense_points(const DenseJob& job, Eigen::Index p0, Eigen::Index p1) {
  switch (job.ncam) {
    case 2:
      dense_cameras<2>(job, p0, p1);
      break;
    case 3:
      dense_cameras<3>(job, p0, p1);
      break;
    case 4:
      dense_cameras<4>(job, p0, p1);
      break;
    default:
      dense_cameras<0>(job, p0, p1);
  }
}
