#pragma once
// The rule of events.detect: foot contact from a landmark's height and vertical velocity,
// and takeoff / touchdown at the changes of contact.
//
// Rule. Let h(f) be the landmark's position along the vertical axis minus ground_m, and
// Δ = 1 / fps. A sample interval [f, f+1] is at rest when both samples are present, both
// heights are <= height_threshold_m and the vertical velocity over the interval,
// |h(f+1) − h(f)| / Δ (the central difference at the interval's midpoint), is
// <= velocity_threshold_mps. A frame is in contact when an interval next to it is at rest,
// in flight when it is present and neither is, missing otherwise.
// Phases (maximal runs of equal state between missing frames) shorter than
// min_phase_frames are absorbed into the phase before them (the first phase of a run is
// kept), so threshold chatter does not produce events.
// Events, at changes of state between two consecutive present frames:
//   touchdown = the first frame of a contact phase that follows a flight phase,
//   takeoff   = the last frame of a contact phase that is followed by a flight phase,
// each at that frame's time, so a contact phase runs from its touchdown to its takeoff frame.
// Both are within one frame of the true instants when the foot rests still on the ground
// and moves faster than the threshold as soon as it leaves it. A change of state across
// missing frames is not an event (its time is unknown); it is counted in
// `changes_across_gaps`.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace kinelab_events {

/// Thresholds of the contact rule.
struct ContactRule {
  double height_threshold_m = 0.05;      ///< at most this high above the ground for contact
  double velocity_threshold_mps = 0.5;   ///< at most this vertical speed for contact
  double ground_m = 0.0;                 ///< ground level along the vertical axis
  int min_phase_frames = 3;              ///< shorter contact/flight phases are absorbed
};

/// A change of contact found by the rule.
struct ContactChange {
  Eigen::Index frame = 0;  ///< row of the event: last contact frame (takeoff) or first (touchdown)
  bool takeoff = false;    ///< true: contact -> flight; false: flight -> contact
};

/// What the rule found in one trajectory.
struct ContactResult {
  std::vector<ContactChange> changes;  ///< in frame order
  std::vector<std::int8_t> state;      ///< per frame: 1 contact, 0 flight, -1 missing
  int changes_across_gaps = 0;         ///< state changes hidden by missing frames
};

/// Applies `rule` to the vertical coordinate `height_m` (NaN where missing) sampled at `fps`.
ContactResult detect_contact_changes(const Eigen::VectorXd& height_m, double fps, const ContactRule& rule);

}  // namespace kinelab_events
