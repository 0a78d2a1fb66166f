#include "event_times.hpp"

#include <cmath>
#include <map>

#include <kinelab/error.hpp>
#include <kinelab/math/event_reference.hpp>
#include <kinelab/suggest.hpp>

namespace kinelab_report {

EventTimes::EventTimes(std::vector<std::shared_ptr<const kinelab::EventList>> lists, std::vector<std::string> labels)
    : lists_(std::move(lists)), labels_(std::move(labels)) {}

double EventTimes::resolve(const kinelab::Value& when, const std::string& where) const {
  if (when.is_number()) {
    if (!std::isfinite(when.as_number())) throw kinelab::DataError(where + ": the time must be finite");
    return when.as_number();
  }
  if (!when.is_string())
    throw kinelab::DataError(where + ": expected a time in s or an event (takeoff, takeoff+0.4, right:touchdown#2)");
  namespace km = kinelab::math;
  km::EventTime p;
  try {
    p = km::parse_event_time(when.as_string());
  } catch (const kinelab::Error& e) {
    throw kinelab::DataError(where + ": " + e.what());
  }
  const bool plain = p.reference.relation == km::EventReference::Relation::none;
  bool label_found = p.label.empty();
  std::vector<const kinelab::EventList*> chosen;
  for (std::size_t i = 0; i < lists_.size(); ++i) {
    const std::string label = i < labels_.size() ? labels_[i] : std::string();
    if (!p.label.empty() && label != p.label) continue;
    label_found = true;
    chosen.push_back(lists_[i].get());
    // Without a label a plain name (takeoff, takeoff#2) is looked for list by list, in input
    // order; with one, in that list.
    if (plain)
      if (const auto t = km::resolve_event_time(p, km::merged_events({lists_[i].get()}))) return *t;
  }
  if (!label_found)
    throw kinelab::DataError(where + ": no events input labelled '" + p.label + "'" +
                             kinelab::did_you_mean(p.label, labels_) + " (the `event_labels` parameter names them)");
  // A before/after reference: over the chosen lists' events merged in time order, so it can
  // tie one foot's events to the other's.
  if (!plain)
    if (const auto t = km::resolve_event_time(p, km::merged_events(chosen))) return *t;
  std::vector<std::string> known;
  for (const auto& n : all()) known.push_back(n.text);
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  throw kinelab::DataError(where + ": no event '" + when.as_string() + "'; the events inputs have: " +
                           (list.empty() ? "none" : list));
}

std::vector<EventTimes::Named> EventTimes::all() const {
  std::vector<Named> out;
  for (std::size_t i = 0; i < lists_.size(); ++i) {
    const std::string label = i < labels_.size() ? labels_[i] + ":" : std::string();
    std::map<std::string, int> seen;
    for (const auto& e : kinelab::math::merged_events({lists_[i].get()}))  // in time order
      out.push_back({label + e.name + "#" + std::to_string(++seen[e.name]), e.name, e.time_s});
  }
  return out;
}

}  // namespace kinelab_report
