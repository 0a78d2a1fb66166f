#include "time_bound.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <kinelab/error.hpp>
#include <kinelab/number_text.hpp>
#include <kinelab/suggest.hpp>
#include <kinelab/value.hpp>

namespace kinelab_draw {

std::string TimeBound::text(const std::string& fallback) const {
  if (time_s) return kinelab::number_text(*time_s) + " s";
  if (event.empty()) return fallback;
  if (offset_s == 0.0) return event;
  return event + (offset_s > 0 ? "+" : "") + kinelab::number_text(offset_s) + " s";
}

TimeBound parse_time_bound(const kinelab::Params& params, const std::string& name) {
  if (!params.has(name)) return {};
  const kinelab::Value& v = params.value(name);
  if (v.is_number()) {
    if (!std::isfinite(v.as_number())) throw kinelab::ParamError(name, "the time must be a finite number of seconds");
    TimeBound b;
    b.time_s = v.as_number();
    return b;
  }
  if (v.is_string() && !v.as_string().empty()) {
    kinelab::math::EventTime t;
    try {
      t = kinelab::math::parse_event_time(v.as_string());
    } catch (const kinelab::Error& e) {
      throw kinelab::ParamError(name, e.what());
    }
    if (!t.label.empty())
      throw kinelab::ParamError(name, "'" + v.as_string() + "': a renderer's events are one list, so its event times "
                                      "take no label ('" + t.label + ":'); give the event, e.g. " +
                                      t.reference.text());
    TimeBound b;
    b.event = t.reference.text();
    b.offset_s = t.offset_s;
    b.reference = std::move(t.reference);
    return b;
  }
  throw kinelab::ParamError(name, "expected a time in seconds (e.g. 0.5) or an event (e.g. takeoff, takeoff-0.2, "
                                  "takeoff#2, touchdown before takeoff)");
}

double resolve_time_bound(const TimeBound& bound, const std::string& param, double fallback_s,
                          const kinelab::EventList* events) {
  if (bound.time_s) return *bound.time_s;
  if (bound.event.empty()) return fallback_s;
  if (!events)
    throw kinelab::DataError(param + ": '" + bound.event + "' is an event name, but no events input is "
                             "connected: give `inputs: {points: <stage>, events: <events stage>}` or a time in s");
  if (const auto e = kinelab::math::resolve_event(bound.reference, events->events)) return e->time_s + bound.offset_s;
  const std::vector<std::string> names = kinelab::math::event_names(events->events);
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  // A name the list lacks gets a suggestion; a known name that the reference does not find
  // (takeoff#3, landing after takeoff) is told apart by the list of names.
  const bool known_name = std::find(names.begin(), names.end(), bound.reference.name) != names.end();
  throw kinelab::DataError(param + ": no event '" + bound.event + "'" +
                           (known_name ? std::string() : kinelab::did_you_mean(bound.reference.name, names)) +
                           "; the events input has: " + (known.empty() ? "none" : known));
}

}  // namespace kinelab_draw
