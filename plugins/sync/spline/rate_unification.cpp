#include "rate_unification.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <span>
#include <thread>
#include <vector>

#include <kinelab/math/cubic_spline.hpp>

namespace kinelab_sync {
namespace {

/// Tolerance (in samples / source frames) for "falls on": larger than the rounding of
/// k·fps/rate (~1e-12 frames for captures of 1e6 frames), far below any real offset.
constexpr double kSnap = 1e-9;

/// Rows per block of the cache-blocked transposes: a block of 64 rows of a frame matrix is
/// at most 64 cache lines per 8 columns, so it stays in L1 while every column is visited.
constexpr Eigen::Index kBlockRows = 64;

/// `src` (rows x cols, row-major) into `dst` (column-major, column c at dst + c * rows).
void to_columns(const double* src, Eigen::Index rows, Eigen::Index cols, double* dst) {
  for (Eigen::Index r0 = 0; r0 < rows; r0 += kBlockRows) {
    const Eigen::Index r1 = std::min(rows, r0 + kBlockRows);
    for (Eigen::Index c = 0; c < cols; ++c)
      for (Eigen::Index r = r0; r < r1; ++r) dst[c * rows + r] = src[r * cols + c];
  }
}

/// The inverse of to_columns.
void to_rows(const double* src, Eigen::Index rows, Eigen::Index cols, double* dst) {
  for (Eigen::Index r0 = 0; r0 < rows; r0 += kBlockRows) {
    const Eigen::Index r1 = std::min(rows, r0 + kBlockRows);
    for (Eigen::Index c = 0; c < cols; ++c)
      for (Eigen::Index r = r0; r < r1; ++r) dst[r * cols + c] = src[c * rows + r];
  }
}

/// Per-thread storage, reused from landmark to landmark (no allocation once grown).
struct Scratch {
  kinelab::math::NaturalCubicSpline su, sv;
  std::vector<double> t, u, v, x;  // knots, their u and v, the sample positions
};

/// Resamples one landmark: `u_in`, `v_in` are its source columns (`rows` frames), `u_out`,
/// `v_out` its columns on the base (base.samples() rows, NaN on entry).
std::int64_t resample_landmark(const double* u_in, const double* v_in, Eigen::Index rows, double offset_rows,
                               double rows_per_sample, const TimeBase& base, std::int64_t max_gap, double* u_out,
                               double* v_out, Scratch& w) {
  auto digitized = [&](Eigen::Index f) { return !std::isnan(u_in[f]) && !std::isnan(v_in[f]); };
  const auto runs = kinelab::math::valid_runs(rows, digitized);
  const auto segments = kinelab::math::bridge_gaps(runs, static_cast<Eigen::Index>(max_gap));
  const double samples_per_row = 1.0 / rows_per_sample;
  std::int64_t written = 0;
  for (const auto& seg : segments) {
    w.t.clear();
    w.u.clear();
    w.v.clear();
    for (Eigen::Index f = seg.begin; f < seg.begin + seg.length; ++f)
      if (digitized(f)) {
        w.t.push_back(static_cast<double>(f));
        w.u.push_back(u_in[f]);
        w.v.push_back(v_in[f]);
      }
    const double t_first = w.t.front(), t_last = w.t.back();
    // Samples k with s(k) = k * rows_per_sample + offset_rows in [t_first, t_last].
    auto k_lo = static_cast<std::int64_t>(std::ceil((t_first - offset_rows) * samples_per_row - kSnap));
    auto k_hi = static_cast<std::int64_t>(std::floor((t_last - offset_rows) * samples_per_row + kSnap));
    k_lo = std::max(k_lo, base.first_k);
    k_hi = std::min(k_hi, base.last_k);
    if (k_hi < k_lo) continue;
    w.x.clear();
    bool all_on_frames = true;  // every sample on a digitized frame: copy, no spline needed
    for (std::int64_t k = k_lo; k <= k_hi; ++k) {
      double s = static_cast<double>(k) * rows_per_sample + offset_rows;
      // s >= t_first - kSnap >= -kSnap, so truncating s + 0.5 rounds to the nearest frame.
      const double nearest = static_cast<double>(static_cast<std::int64_t>(s + 0.5));
      if (std::fabs(s - nearest) <= kSnap) {
        s = nearest;  // on a source frame: its value exactly
      } else {
        all_on_frames = false;
      }
      s = std::clamp(s, t_first, t_last);
      if (all_on_frames && !digitized(static_cast<Eigen::Index>(s))) all_on_frames = false;  // in a short gap
      w.x.push_back(s);
    }
    double* const uo = u_out + (k_lo - base.first_k);
    double* const vo = v_out + (k_lo - base.first_k);
    const std::size_t m = w.x.size();
    if (all_on_frames) {  // e.g. the camera that runs at the common rate
      for (std::size_t i = 0; i < m; ++i) {
        const auto f = static_cast<Eigen::Index>(w.x[i]);
        uo[i] = u_in[f];
        vo[i] = v_in[f];
      }
      written += static_cast<std::int64_t>(m);
      continue;
    }
    if (w.t.size() == 1) {  // a single digitized frame: only a sample on that frame gets it
      for (std::size_t i = 0; i < m; ++i)
        if (w.x[i] == t_first) {
          uo[i] = w.u[0];
          vo[i] = w.v[0];
          ++written;
        }
      continue;
    }
    w.su.fit(w.t, w.u);
    w.sv.fit_on_knots_of(w.su, w.v);  // u and v share the knots: one factorisation
    w.su.evaluate_sorted(w.x, std::span<double>(uo, m));
    w.sv.evaluate_sorted(w.x, std::span<double>(vo, m));
    written += static_cast<std::int64_t>(m);
  }
  return written;
}

}  // namespace

TimeBase time_base_for(double t_begin_s, double t_end_s, double rate_hz) {
  TimeBase base;
  base.rate_hz = rate_hz;
  base.first_k = static_cast<std::int64_t>(std::ceil(t_begin_s * rate_hz - kSnap));
  base.last_k = static_cast<std::int64_t>(std::floor(t_end_s * rate_hz + kSnap));
  return base;
}

kinelab::Points2D resample(const kinelab::Points2D& source, double sync_frame, const TimeBase& base,
                           std::int64_t max_gap, unsigned threads, ResampleReport& report) {
  kinelab::Points2D out;
  out.camera = source.camera;
  out.landmarks = source.landmarks;
  out.fps = base.rate_hz;
  out.first_frame = base.first_k;
  out.t0_s = static_cast<double>(base.first_k) / base.rate_hz;
  out.image_width_px = source.image_width_px;
  out.image_height_px = source.image_height_px;
  if (source.frames() == 0 || base.samples() <= 0) {
    out.resize_missing(static_cast<Eigen::Index>(std::max<std::int64_t>(base.samples(), 0)));
    report.missing = out.frames() * out.landmark_count();
    return out;
  }
  out.uv_px.resize(static_cast<Eigen::Index>(base.samples()), 2 * out.landmark_count());  // all written below
  // Source row of sample k: s(k) = (k / rate) * fps + sync_frame − first_frame.
  const double rows_per_sample = source.fps / base.rate_hz;
  const double offset_rows = sync_frame - static_cast<double>(source.first_frame);

  // Work on column-major copies (each coordinate contiguous); transpose back at the end.
  const Eigen::Index landmarks = source.landmark_count();
  const Eigen::Index rows_in = source.frames(), rows_out = out.frames(), cols = 2 * landmarks;
  std::vector<double> in_cols(static_cast<std::size_t>(rows_in * cols));
  to_columns(source.uv_px.data(), rows_in, cols, in_cols.data());
  std::vector<double> out_cols(static_cast<std::size_t>(rows_out * cols), std::numeric_limits<double>::quiet_NaN());

  const unsigned workers = static_cast<unsigned>(std::clamp<Eigen::Index>(threads, 1, std::max<Eigen::Index>(landmarks, 1)));
  std::atomic<Eigen::Index> next{0};
  std::vector<std::int64_t> interpolated(workers, 0);
  std::vector<std::exception_ptr> errors(workers);
  auto work = [&](unsigned w) {
    try {
      Scratch scratch;
      for (Eigen::Index l; (l = next.fetch_add(1)) < landmarks;)
        interpolated[w] += resample_landmark(in_cols.data() + 2 * l * rows_in, in_cols.data() + (2 * l + 1) * rows_in,
                                             rows_in, offset_rows, rows_per_sample, base, max_gap,
                                             out_cols.data() + 2 * l * rows_out, out_cols.data() + (2 * l + 1) * rows_out,
                                             scratch);
    } catch (...) {
      errors[w] = std::current_exception();
      next.store(landmarks);  // stop the other workers
    }
  };
  if (workers == 1) {
    work(0);
  } else {
    std::vector<std::thread> pool;
    for (unsigned w = 0; w < workers; ++w) pool.emplace_back(work, w);
    for (auto& th : pool) th.join();
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  to_rows(out_cols.data(), rows_out, cols, out.uv_px.data());
  report.interpolated = 0;
  for (auto n : interpolated) report.interpolated += n;
  report.missing = out.frames() * out.landmark_count() - report.interpolated;
  return out;
}

}  // namespace kinelab_sync
