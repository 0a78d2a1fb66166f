#pragma once
// A time a renderer is told to draw at or from/to: seconds, or an event time of the SDK's
// grammar (kinelab/math/event_reference.hpp: "takeoff", "takeoff#2-0.2", "touchdown before
// takeoff+0.1"; no label: a renderer's events are one list), read from a parameter and
// resolved against an EventList.
#include <optional>
#include <string>

#include <kinelab/math/event_reference.hpp>
#include <kinelab/params.hpp>
#include <kinelab/plugin.hpp>

namespace kinelab_draw {

/// A time in seconds, or an event reference with an optional offset in seconds; unset
/// means the caller's fallback (the trial's start or end).
struct TimeBound {
  std::optional<double> time_s;  ///< a time, s
  std::string event;             ///< the event reference, normalised (when time_s is unset and this is not empty)
  double offset_s = 0.0;         ///< added to the event's time, s
  kinelab::math::EventReference reference;  ///< the parsed `event`
  bool set() const { return time_s.has_value() || !event.empty(); }
  /// "1.25 s", "takeoff-0.2 s" or `fallback` when unset, for messages and titles.
  std::string text(const std::string& fallback) const;
};

/// The bound in parameter `name` (unset when the parameter is not given). Throws
/// kinelab::ParamError for a non-finite time, a value that is neither number nor event
/// time, or an event time with a label.
TimeBound parse_time_bound(const kinelab::Params& params, const std::string& name);

/// The bound's time, s: `fallback_s` when unset, the event's time plus the offset for an
/// event; `events` is searched in its order (the renderers pass their lists merged in time
/// order, so a plain name is its first occurrence in time and #k the k-th). Throws kinelab::DataError naming `param` for an unknown event (with did-you-mean)
/// or an event bound without an events input (`events` nullptr).
double resolve_time_bound(const TimeBound& bound, const std::string& param, double fallback_s,
                          const kinelab::EventList* events);

}  // namespace kinelab_draw
