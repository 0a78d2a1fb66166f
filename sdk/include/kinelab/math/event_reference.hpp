#pragma once
/// \file
/// Naming one event of a trial in a config, relative to others:
///
///     takeoff                                    the first event named takeoff
///     takeoff#2                                  the second one
///     touchdown before takeoff                   the last touchdown before the first takeoff
///     right_touchdown after takeoff              the first right_touchdown after it
///     right_takeoff after right_touchdown after takeoff   (read from the right: after the landing)
///
/// `A before B` is the last A strictly before B's time, `A after B` the first A strictly
/// after it; B is itself a reference, so chains read from the right. Events of several
/// lists are merged in time order first (merged_events), so a reference can tie the events
/// of one foot to those of the other.

#include <optional>
#include <string>
#include <vector>

#include "kinelab/data/series.hpp"
#include "kinelab/toolkit_export.hpp"
#include "kinelab/value.hpp"

namespace kinelab::math {

/// A parsed reference (file comment).
struct KINELAB_TOOLKIT_EXPORT EventReference {
  std::string name;      ///< event name
  int occurrence = 1;    ///< k of `name#k` (1 = first); used when there is no anchor
  enum class Relation { none, before, after } relation = Relation::none;  ///< to the anchor
  std::vector<EventReference> anchor;  ///< the anchor (one element) when relation is not none

  /// The reference as written, normalised ("touchdown before takeoff").
  std::string text() const;
};

/// Parses `text`. Throws kinelab::Error saying what is wrong (an empty name, a `#` not
/// followed by a whole number >= 1, `before`/`after` without an event on both sides).
KINELAB_TOOLKIT_EXPORT EventReference parse_event_reference(const std::string& text);

/// The reference in `value` (a string), an entry of map parameter `param` at `key` (empty
/// for the parameter itself). Throws kinelab::ParamError(param, key, ...) when `value` is not
/// a string or does not parse, so the host reports it at that key.
KINELAB_TOOLKIT_EXPORT EventReference event_reference_param(const Value& value, const std::string& param,
                                                            const std::string& key);

/// Every event of `lists`, in time order (stable: equal times keep list order).
KINELAB_TOOLKIT_EXPORT std::vector<Event> merged_events(const std::vector<const EventList*>& lists);

/// A time a config gives by an event: `[label:]<reference>[+seconds|-seconds]`, e.g.
///
///     takeoff+0.4                        0.4 s after the first takeoff
///     touchdown before takeoff-0.05      50 ms before the last touchdown before it
///     right:touchdown#2                  the second touchdown of the list labelled right
///
/// <reference> is an event reference as above. The offset is what follows the first '+' or
/// '-' (not the first character) after which the rest is a finite number: a name such as
/// toe-off keeps its '-' ("toe-off-0.1" is toe-off, −0.1 s), but a name that itself ends in
/// "-<number>" is read as a name and an offset. The label is what precedes the first ':'. What a label names (one of several events inputs) is the
/// plugin's to say: render.* and metric plugins merge their lists and take none; the
/// report's `event_labels` name its inputs.
struct KINELAB_TOOLKIT_EXPORT EventTime {
  std::string label;            ///< "" when none is given
  EventReference reference;     ///< the event
  double offset_s = 0.0;        ///< added to the event's time, s

  /// Normalised, as parse_event_time reads it back: "right:touchdown#2-0.05".
  std::string text() const;
};

/// Parses `text` (grammar above). Throws kinelab::Error saying what is wrong: what
/// parse_event_reference refuses, no event, or other than one word before ':'.
KINELAB_TOOLKIT_EXPORT EventTime parse_event_time(const std::string& text);

/// The time `t` names among `events` (in time order): its reference's event plus the
/// offset, or nullopt when the reference finds no event. The label is not looked at: the
/// caller picks the events the label names.
KINELAB_TOOLKIT_EXPORT std::optional<double> resolve_event_time(const EventTime& t, const std::vector<Event>& events);

/// The event `ref` names among `events` (in time order), or nullopt when there is none.
KINELAB_TOOLKIT_EXPORT std::optional<Event> resolve_event(const EventReference& ref, const std::vector<Event>& events);

/// "touchdown before takeoff (0.200 s)": the reference and the time of the event it found
/// (three decimals: a millisecond), for the descriptions of measures.
KINELAB_TOOLKIT_EXPORT std::string found_text(const EventReference& ref, const Event& event);

/// The distinct names of `events`, in order of first appearance, for messages.
KINELAB_TOOLKIT_EXPORT std::vector<std::string> event_names(const std::vector<Event>& events);

}  // namespace kinelab::math
