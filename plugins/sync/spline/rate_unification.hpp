#pragma once
// Resampling one camera's Points2D onto the common time base with natural cubic splines
// (the paper's rate unification).

#include <cstdint>
#include <vector>

#include <kinelab/data/points2d.hpp>
#include <kinelab/plugin.hpp>

namespace kinelab_sync {

/// The common time base: sample k is at time k / rate_hz seconds after the sync event.
struct TimeBase {
  double rate_hz = 0.0;        ///< samples per second
  std::int64_t first_k = 0;    ///< first sample
  std::int64_t last_k = -1;    ///< last sample
  std::int64_t samples() const { return last_k - first_k + 1; }
};

/// Time (s after the sync event) of row `row` of a camera whose frame `sync_frame` shows
/// the sync event: (frame − sync_frame) / fps with frame = first_frame + row.
inline double row_time_s(const kinelab::Points2D& p, double sync_frame, double row) {
  return (static_cast<double>(p.first_frame) + row - sync_frame) / p.fps;
}

/// What resampling did.
struct ResampleReport {
  std::int64_t interpolated = 0;  ///< output samples computed from the spline
  std::int64_t missing = 0;       ///< output samples left missing (outside spans or long gaps)
};

/// Samples k whose time lies in [t_begin_s, t_end_s], on a base of `rate_hz`
/// (to within 1e-9 samples, so a sample that coincides with a boundary is inside).
TimeBase time_base_for(double t_begin_s, double t_end_s, double rate_hz);

/// `source` resampled onto `base`: for every landmark, runs of digitized frames joined
/// across gaps of at most `max_gap` frames get one natural cubic spline per coordinate
/// (knots at the camera's frames), evaluated at the base's sample times; samples outside a
/// joined run (before the first or after the last digitized frame, or in a longer gap) are
/// missing. A sample that falls on a source frame (within 1e-9 frames) takes that frame's
/// value exactly. Uses up to `threads` threads.
kinelab::Points2D resample(const kinelab::Points2D& source, double sync_frame, const TimeBase& base,
                           std::int64_t max_gap, unsigned threads, ResampleReport& report);

/// resample() of several cameras onto one base at once (one pool of threads for all their
/// landmarks); `sync_frames` and the returned reports are per camera, in order. With `ctx`,
/// reports progress per block of landmarks and throws kinelab::Error when a stop is requested.
std::vector<kinelab::Points2D> resample_cameras(const std::vector<const kinelab::Points2D*>& sources,
                                                const std::vector<double>& sync_frames, const TimeBase& base,
                                                std::int64_t max_gap, unsigned threads,
                                                std::vector<ResampleReport>& reports,
                                                kinelab::StageContext* ctx = nullptr);

}  // namespace kinelab_sync
