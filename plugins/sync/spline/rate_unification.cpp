#include "rate_unification.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <span>
#include <system_error>
#include <thread>
#include <vector>

#include <kinelab/error.hpp>

#include "uninitialized_allocator.hpp"
#include <kinelab/math/cubic_spline.hpp>

namespace kinelab_sync {
namespace {

/// Tolerance (in samples / source frames) for "falls on": larger than the rounding of
/// k·fps/rate (~1e-12 frames for captures of 1e6 frames), far below any real offset.
constexpr double kSnap = 1e-9;

/// Landmarks resampled together: their u, v in a row are 4 × 16 bytes, one cache line's
/// worth, so a block visits each source and output row once for four landmarks.
constexpr Eigen::Index kBlock = 4;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// How many rows ahead the block loops prefetch (a row is a few nanoseconds of work, a
/// cache miss some hundred).
constexpr Eigen::Index kPrefetchRows = 16;

/// Prefetches the u, v of `count` landmarks starting at `p` (at most two cache lines).
inline void prefetch_block(const double* p, Eigen::Index count, bool for_writing) {
  const double* last = p + 2 * count - 1;
  if (for_writing) {
    __builtin_prefetch(p, 1);
    __builtin_prefetch(last, 1);
  } else {
    __builtin_prefetch(p, 0);
    __builtin_prefetch(last, 0);
  }
}

/// Storage that is written before it is read: not zeroed when it grows.
using Column = std::vector<double, UninitializedAllocator<double>>;

/// One landmark of a block: its knots and its resampled columns.
struct LandmarkColumns {
  Column t, u, v;  // digitized frames (knots) and their u, v; `knots` of them are used
  std::size_t knots = 0;
  Column u_out, v_out;  // the result on the base (every row written), NaN = missing
};

/// Per-thread storage, reused from block to block (no allocation once grown).
struct Scratch {
  kinelab::math::NaturalCubicSpline spline;
  LandmarkColumns landmark[kBlock];
  std::vector<double> x;            // sample positions the spline evaluates
  std::vector<Eigen::Index> x_row;  // their output rows
  std::vector<double> value;        // the spline's values there
};

/// The digitized frames of landmarks [l0, l0 + count) of `source`, in one pass over its rows.
void gather_knots(const kinelab::Points2D& source, Eigen::Index l0, Eigen::Index count, Scratch& w) {
  const Eigen::Index rows = source.frames(), stride = source.uv_px.cols();
  for (Eigen::Index b = 0; b < count; ++b) {
    auto& c = w.landmark[b];
    c.knots = 0;
    for (auto* v : {&c.t, &c.u, &c.v})
      if (v->size() < static_cast<std::size_t>(rows)) v->resize(static_cast<std::size_t>(rows));
  }
  const double* in = source.uv_px.data() + 2 * l0;
  for (Eigen::Index f = 0; f < rows; ++f, in += stride) {
    // Rows are far apart (2 × landmarks doubles), which the hardware prefetchers follow
    // poorly: fetch ahead (measured 20-25 % faster on the e2e capture).
    if (f + kPrefetchRows < rows) prefetch_block(in + kPrefetchRows * stride, count, false);
    for (Eigen::Index b = 0; b < count; ++b) {
      const double u = in[2 * b], v = in[2 * b + 1];
      if (std::isnan(u) || std::isnan(v)) continue;
      auto& c = w.landmark[b];
      c.t[c.knots] = static_cast<double>(f);
      c.u[c.knots] = u;
      c.v[c.knots] = v;
      ++c.knots;
    }
  }
}

/// Resamples one landmark from its knots into c.u_out, c.v_out (base.samples() each, every
/// one written: a value or NaN); returns the number of values.
std::int64_t resample_landmark(LandmarkColumns& c, double offset_rows, double rows_per_sample, const TimeBase& base,
                               std::int64_t max_gap, Scratch& w) {
  const auto out_rows = static_cast<std::size_t>(base.samples());
  c.u_out.resize(out_rows);
  c.v_out.resize(out_rows);
  double* const u_out = c.u_out.data();
  double* const v_out = c.v_out.data();
  auto set_missing = [&](Eigen::Index from, Eigen::Index to) {
    for (Eigen::Index r = from; r < to; ++r) u_out[r] = v_out[r] = kNaN;
  };
  const double samples_per_row = 1.0 / rows_per_sample;
  // A gap of more than `max_gap` missing frames ends a segment (kinelab::math::bridge_gaps).
  const double longest_bridged = static_cast<double>(std::max<std::int64_t>(max_gap, 0));
  const double* const t = c.t.data();
  Eigen::Index done = 0;  // output rows [0, done) are written
  std::int64_t written = 0;
  for (std::size_t j0 = 0, j1; j0 < c.knots; j0 = j1) {
    j1 = j0 + 1;
    while (j1 < c.knots && t[j1] - t[j1 - 1] - 1.0 <= longest_bridged) ++j1;
    const double t_first = t[j0], t_last = t[j1 - 1];
    // Samples k with s(k) = k * rows_per_sample + offset_rows in [t_first, t_last].
    auto k_lo = static_cast<std::int64_t>(std::ceil((t_first - offset_rows) * samples_per_row - kSnap));
    auto k_hi = static_cast<std::int64_t>(std::floor((t_last - offset_rows) * samples_per_row + kSnap));
    k_lo = std::max(k_lo, base.first_k);
    k_hi = std::min(k_hi, base.last_k);
    if (k_hi < k_lo) continue;
    set_missing(done, static_cast<Eigen::Index>(k_lo - base.first_k));
    // A sample on a digitized frame takes that frame's value; the others go to the spline.
    w.x.clear();
    w.x_row.clear();
    std::size_t j = j0;  // the last knot at or before the sample
    for (std::int64_t k = k_lo; k <= k_hi; ++k) {
      double s = static_cast<double>(k) * rows_per_sample + offset_rows;
      // s >= t_first - kSnap >= -kSnap, so truncating s + 0.5 rounds to the nearest frame.
      const double nearest = static_cast<double>(static_cast<std::int64_t>(s + 0.5));
      const bool on_frame = std::fabs(s - nearest) <= kSnap;
      if (on_frame) s = nearest;
      s = std::clamp(s, t_first, t_last);
      while (j + 1 < j1 && t[j + 1] <= s) ++j;
      const auto row = static_cast<Eigen::Index>(k - base.first_k);
      if (on_frame && t[j] == s) {
        u_out[row] = c.u[j];
        v_out[row] = c.v[j];
        ++written;
      } else {
        w.x.push_back(s);
        w.x_row.push_back(row);
      }
    }
    done = static_cast<Eigen::Index>(k_hi - base.first_k) + 1;
    const std::size_t m = w.x.size();
    if (m == 0) continue;
    if (j1 - j0 == 1) {  // a single digitized frame: only a sample on that frame gets it
      for (std::size_t i = 0; i < m; ++i) {
        const bool hit = w.x[i] == t_first;
        u_out[w.x_row[i]] = hit ? c.u[j0] : kNaN;
        v_out[w.x_row[i]] = hit ? c.v[j0] : kNaN;
        written += hit;
      }
      continue;
    }
    // u and v share the knots: one factorisation, the second fit reuses it.
    const std::span<const double> knots(t + j0, j1 - j0);
    w.value.resize(m);
    w.spline.fit(knots, std::span<const double>(c.u.data() + j0, j1 - j0));
    w.spline.evaluate_sorted(w.x, w.value);
    for (std::size_t i = 0; i < m; ++i) u_out[w.x_row[i]] = w.value[i];
    w.spline.fit_on_knots_of(w.spline, std::span<const double>(c.v.data() + j0, j1 - j0));
    w.spline.evaluate_sorted(w.x, w.value);
    for (std::size_t i = 0; i < m; ++i) v_out[w.x_row[i]] = w.value[i];
    written += static_cast<std::int64_t>(m);
  }
  set_missing(done, static_cast<Eigen::Index>(out_rows));
  return written;
}

/// Writes the block's resampled columns into landmarks [l0, l0 + count) of `out`, in one
/// pass over its rows.
void scatter_columns(const Scratch& w, Eigen::Index l0, Eigen::Index count, kinelab::Points2D& out) {
  const Eigen::Index rows = out.frames(), stride = out.uv_px.cols();
  double* row = out.uv_px.data() + 2 * l0;
  for (Eigen::Index r = 0; r < rows; ++r, row += stride) {
    if (r + kPrefetchRows < rows) prefetch_block(row + kPrefetchRows * stride, count, true);
    for (Eigen::Index b = 0; b < count; ++b) {
      row[2 * b] = w.landmark[b].u_out[r];
      row[2 * b + 1] = w.landmark[b].v_out[r];
    }
  }
}

}  // namespace

TimeBase time_base_for(double t_begin_s, double t_end_s, double rate_hz) {
  TimeBase base;
  base.rate_hz = rate_hz;
  base.first_k = static_cast<std::int64_t>(std::ceil(t_begin_s * rate_hz - kSnap));
  base.last_k = static_cast<std::int64_t>(std::floor(t_end_s * rate_hz + kSnap));
  return base;
}

std::vector<kinelab::Points2D> resample_cameras(const std::vector<const kinelab::Points2D*>& sources,
                                                const std::vector<double>& sync_frames, const TimeBase& base,
                                                std::int64_t max_gap, unsigned threads,
                                                std::vector<ResampleReport>& reports, kinelab::StageContext* ctx) {
  const std::size_t cameras = sources.size();
  std::vector<kinelab::Points2D> out(cameras);
  reports.assign(cameras, ResampleReport{});
  // The work: blocks of landmarks of every camera. Each block gathers its knots from the
  // source, resamples them into columns, and writes those into the result (blocks' columns
  // do not overlap). One pool of threads, whose scratch serves every camera.
  struct Block {
    std::size_t camera;
    Eigen::Index first_landmark, landmarks;
  };
  std::vector<Block> blocks;
  for (std::size_t c = 0; c < cameras; ++c) {
    const kinelab::Points2D& source = *sources[c];
    kinelab::Points2D& o = out[c];
    o.camera = source.camera;
    o.landmarks = source.landmarks;
    o.fps = base.rate_hz;
    o.first_frame = base.first_k;
    o.t0_s = static_cast<double>(base.first_k) / base.rate_hz;
    o.image_width_px = source.image_width_px;
    o.image_height_px = source.image_height_px;
    if (source.frames() == 0 || base.samples() <= 0) {
      o.resize_missing(static_cast<Eigen::Index>(std::max<std::int64_t>(base.samples(), 0)));
      continue;
    }
    o.uv_px.resize(static_cast<Eigen::Index>(base.samples()), 2 * o.landmark_count());  // all written below
    for (Eigen::Index l0 = 0; l0 < source.landmark_count(); l0 += kBlock)
      blocks.push_back({c, l0, std::min(kBlock, source.landmark_count() - l0)});
  }
  const auto total = static_cast<Eigen::Index>(blocks.size());
  const unsigned workers = static_cast<unsigned>(std::clamp<Eigen::Index>(threads, 1, std::max<Eigen::Index>(total, 1)));
  std::atomic<Eigen::Index> next{0}, done{0};
  std::vector<std::vector<std::int64_t>> interpolated(workers, std::vector<std::int64_t>(cameras, 0));
  std::vector<std::exception_ptr> errors(workers);
  auto work = [&](unsigned w) {
    try {
      Scratch scratch;
      for (Eigen::Index i; (i = next.fetch_add(1)) < total;) {
        const Block& block = blocks[static_cast<std::size_t>(i)];
        const kinelab::Points2D& source = *sources[block.camera];
        // Source row of sample k: s(k) = (k / rate) * fps + sync_frame − first_frame.
        const double rows_per_sample = source.fps / base.rate_hz;
        const double offset_rows = sync_frames[block.camera] - static_cast<double>(source.first_frame);
        gather_knots(source, block.first_landmark, block.landmarks, scratch);
        for (Eigen::Index b = 0; b < block.landmarks; ++b)
          interpolated[w][block.camera] +=
              resample_landmark(scratch.landmark[b], offset_rows, rows_per_sample, base, max_gap, scratch);
        scatter_columns(scratch, block.first_landmark, block.landmarks, out[block.camera]);
        if (ctx) {
          const Eigen::Index finished = done.fetch_add(1) + 1;
          ctx->progress(static_cast<double>(finished) / static_cast<double>(total),
                        std::to_string(finished) + " of " + std::to_string(total) + " landmark blocks resampled");
          if (ctx->stop_requested()) throw kinelab::Error("sync.spline stopped at the user's request");
        }
      }
    } catch (...) {
      errors[w] = std::current_exception();
      next.store(total);  // stop the other workers
    }
  };
  if (workers == 1) {
    work(0);
  } else {
    std::vector<std::thread> pool;
    try {
      for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work, w);
    } catch (const std::system_error&) {  // fewer threads: the blocks are shared out all the same
    }
    work(0);
    for (auto& th : pool) th.join();
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  for (std::size_t c = 0; c < cameras; ++c) {
    for (const auto& counts : interpolated) reports[c].interpolated += counts[c];
    reports[c].missing = out[c].frames() * out[c].landmark_count() - reports[c].interpolated;
  }
  return out;
}

kinelab::Points2D resample(const kinelab::Points2D& source, double sync_frame, const TimeBase& base,
                           std::int64_t max_gap, unsigned threads, ResampleReport& report) {
  std::vector<ResampleReport> reports;
  auto out = resample_cameras({&source}, {sync_frame}, base, max_gap, threads, reports);
  report = reports.front();
  return std::move(out.front());
}

}  // namespace kinelab_sync
