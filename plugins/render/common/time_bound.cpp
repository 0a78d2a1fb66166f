#include "time_bound.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>
#include <vector>

#include <kinelab/error.hpp>
#include <kinelab/number_text.hpp>
#include <kinelab/suggest.hpp>
#include <kinelab/value.hpp>

namespace kinelab_draw {

namespace {

// "takeoff", "takeoff-0.2", "touchdown+0.15": the event and its offset. A name that itself
// ends in "-<number>" is read as name and offset; event names of the stock plugins do not.
TimeBound parse_event_bound(const std::string& text) {
  TimeBound b;
  b.event = text;
  const auto sign = text.find_last_of("+-");
  if (sign == std::string::npos || sign == 0) return b;
  double offset = 0.0;
  const char* first = text.data() + sign + 1;
  const char* last = text.data() + text.size();
  const auto r = std::from_chars(first, last, offset);
  if (r.ec != std::errc() || r.ptr != last || first == last) return b;
  b.event = text.substr(0, sign);
  b.offset_s = text[sign] == '-' ? -offset : offset;
  return b;
}

}  // namespace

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
    return TimeBound{v.as_number(), "", 0.0};
  }
  if (v.is_string() && !v.as_string().empty()) return parse_event_bound(v.as_string());
  throw kinelab::ParamError(name, "expected a time in seconds (e.g. 0.5) or an event name (e.g. takeoff, takeoff-0.2)");
}

double resolve_time_bound(const TimeBound& bound, const std::string& param, double fallback_s,
                          const kinelab::EventList* events) {
  if (bound.time_s) return *bound.time_s;
  if (bound.event.empty()) return fallback_s;
  if (!events)
    throw kinelab::DataError(param + ": '" + bound.event + "' is an event name, but no events input is "
                             "connected: give `inputs: {points: <stage>, events: <events stage>}` or a time in s");
  std::vector<std::string> names;
  for (const auto& e : events->events) {
    if (e.name == bound.event) return e.time_s + bound.offset_s;
    if (std::find(names.begin(), names.end(), e.name) == names.end()) names.push_back(e.name);
  }
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw kinelab::DataError(param + ": no event '" + bound.event + "'" + kinelab::did_you_mean(bound.event, names) +
                           "; the events input has: " + (known.empty() ? "none" : known));
}

}  // namespace kinelab_draw
