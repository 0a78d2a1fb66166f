#include "contact_events.hpp"

#include <cmath>

#include <kinelab/math/sample_runs.hpp>

namespace kinelab_events {

ContactResult detect_contact_changes(const Eigen::VectorXd& height_m, double fps, const ContactRule& rule) {
  ContactResult result;
  const Eigen::Index n = height_m.size();
  result.state.assign(static_cast<std::size_t>(n), -1);
  auto st = [&](Eigen::Index f) -> std::int8_t& { return result.state[static_cast<std::size_t>(f)]; };
  auto low = [&](Eigen::Index f) { return height_m[f] - rule.ground_m <= rule.height_threshold_m; };

  for (Eigen::Index f = 0; f < n; ++f)
    if (std::isfinite(height_m[f])) st(f) = 0;
  // Intervals at rest mark both their frames as contact.
  for (Eigen::Index f = 0; f + 1 < n; ++f) {
    if (st(f) < 0 || st(f + 1) < 0) continue;
    const double speed_mps = std::abs(height_m[f + 1] - height_m[f]) * fps;
    if (low(f) && low(f + 1) && speed_mps <= rule.velocity_threshold_mps) st(f) = st(f + 1) = 1;
  }

  Eigen::VectorXd present = height_m;
  for (Eigen::Index f = 0; f < n; ++f)
    if (st(f) < 0) present[f] = std::nan("");
  std::int8_t last_state_before_gap = -1;
  for (const kinelab::math::SampleRun& run : kinelab::math::finite_runs(present)) {
    const Eigen::Index end = run.begin + run.length;
    // Absorb phases shorter than min_phase_frames into the phase before them.
    Eigen::Index phase_begin = run.begin;
    while (phase_begin < end) {
      Eigen::Index phase_end = phase_begin;
      while (phase_end < end && st(phase_end) == st(phase_begin)) ++phase_end;
      if (phase_begin > run.begin && phase_end - phase_begin < rule.min_phase_frames) {
        for (Eigen::Index f = phase_begin; f < phase_end; ++f) st(f) = st(phase_begin - 1);
        // Merged into the previous phase (which may now join the next one): rescan from
        // the previous phase's first frame.
        Eigen::Index b = phase_begin - 1;
        while (b > run.begin && st(b - 1) == st(b)) --b;
        phase_begin = b;
        continue;
      }
      phase_begin = phase_end;
    }
    if (last_state_before_gap >= 0 && last_state_before_gap != st(run.begin)) ++result.changes_across_gaps;
    for (Eigen::Index f = run.begin + 1; f < end; ++f) {
      if (st(f) == st(f - 1)) continue;
      const bool takeoff = st(f) == 0;
      result.changes.push_back({takeoff ? f - 1 : f, takeoff});
    }
    last_state_before_gap = st(end - 1);
  }
  return result;
}

}  // namespace kinelab_events
