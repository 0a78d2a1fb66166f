// Event references ("touchdown before takeoff"); the grammar is in event_reference.hpp.
#include "kinelab/math/event_reference.hpp"

#include <algorithm>
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "kinelab/error.hpp"

namespace kinelab::math {
namespace {

std::vector<std::string> words_of(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

EventReference parse_words(const std::vector<std::string>& w, std::size_t from, const std::string& text) {
  if (from >= w.size()) throw Error("event reference '" + text + "': an event name is missing after before/after");
  EventReference ref;
  const std::string& word = w[from];
  if (word == "before" || word == "after")
    throw Error("event reference '" + text + "': an event name is missing before '" + word + "'");
  const auto hash = word.find('#');
  ref.name = word.substr(0, hash);
  if (ref.name.empty()) throw Error("event reference '" + text + "': the event name is empty");
  if (hash != std::string::npos) {
    const char* first = word.data() + hash + 1;
    const char* last = word.data() + word.size();
    const auto r = std::from_chars(first, last, ref.occurrence);
    if (r.ec != std::errc() || r.ptr != last || ref.occurrence < 1)
      throw Error("event reference '" + text + "': '#' must be followed by a whole number >= 1 (takeoff#2)");
  }
  if (from + 1 == w.size()) return ref;
  const std::string& relation = w[from + 1];
  if (relation != "before" && relation != "after")
    throw Error("event reference '" + text + "': expected 'before' or 'after' after '" + word + "', got '" +
                relation + "'");
  if (hash != std::string::npos)
    throw Error("event reference '" + text + "': '#' and before/after do not go together");
  ref.relation = relation == "before" ? EventReference::Relation::before : EventReference::Relation::after;
  ref.anchor.push_back(parse_words(w, from + 2, text));
  return ref;
}

}  // namespace

std::string EventReference::text() const {
  std::string t = name;
  if (relation == Relation::none) return occurrence == 1 ? t : t + "#" + std::to_string(occurrence);
  return t + (relation == Relation::before ? " before " : " after ") + anchor.front().text();
}

EventReference parse_event_reference(const std::string& text) { return parse_words(words_of(text), 0, text); }

EventReference event_reference_param(const Value& value, const std::string& param, const std::string& key) {
  if (!value.is_string())
    throw ParamError(param, key, "expected an event reference such as 'takeoff' or 'touchdown before takeoff', got " +
                                     value.to_text());
  try {
    return parse_event_reference(value.as_string());
  } catch (const ParamError&) {
    throw;
  } catch (const Error& e) {
    throw ParamError(param, key, e.what());
  }
}

EventTime parse_event_time(const std::string& text) {
  EventTime t;
  std::string rest = text;
  while (!rest.empty() && std::isspace(static_cast<unsigned char>(rest.back()))) rest.pop_back();
  // The offset: the first '+' or '-' (not at the start) after which the rest is a finite
  // number: "takeoff+1e-3", "toe-off-0.1". Anything else ("toe-off") belongs to the name.
  for (std::size_t sign = 1; sign < rest.size(); ++sign) {
    if (rest[sign] != '+' && rest[sign] != '-') continue;
    const char* first = rest.data() + sign + 1;
    const char* last = rest.data() + rest.size();
    double offset = 0.0;
    const auto r = std::from_chars(first, last, offset);
    if (r.ec != std::errc() || r.ptr != last || first == last || !std::isfinite(offset)) continue;
    t.offset_s = rest[sign] == '-' ? -offset : offset;
    rest.resize(sign);
    break;
  }
  if (const auto colon = rest.find(':'); colon != std::string::npos) {
    const auto label = words_of(rest.substr(0, colon));
    if (label.size() != 1) throw Error("event time '" + text + "': expected one label before ':' (right:touchdown)");
    t.label = label.front();
    rest.erase(0, colon + 1);
  }
  const auto words = words_of(rest);
  if (words.empty()) throw Error("event time '" + text + "' names no event");
  t.reference = parse_words(words, 0, text);
  return t;
}

std::string EventTime::text() const {
  std::string t = (label.empty() ? "" : label + ":") + reference.text();
  if (offset_s == 0.0) return t;
  char number[64];
  std::snprintf(number, sizeof number, "%.15g", std::abs(offset_s));
  return t + (offset_s < 0 ? "-" : "+") + number;
}

std::optional<double> resolve_event_time(const EventTime& t, const std::vector<Event>& events) {
  const auto e = resolve_event(t.reference, events);
  if (!e) return std::nullopt;
  return e->time_s + t.offset_s;
}

std::vector<Event> merged_events(const std::vector<const EventList*>& lists) {
  std::vector<Event> all;
  for (const EventList* l : lists) all.insert(all.end(), l->events.begin(), l->events.end());
  std::stable_sort(all.begin(), all.end(), [](const Event& a, const Event& b) { return a.time_s < b.time_s; });
  return all;
}

std::optional<Event> resolve_event(const EventReference& ref, const std::vector<Event>& events) {
  if (ref.relation == EventReference::Relation::none) {
    int seen = 0;
    for (const Event& e : events)
      if (e.name == ref.name && ++seen == ref.occurrence) return e;
    return std::nullopt;
  }
  const auto anchor = resolve_event(ref.anchor.front(), events);
  if (!anchor) return std::nullopt;
  std::optional<Event> found;
  for (const Event& e : events) {
    if (e.name != ref.name) continue;
    if (ref.relation == EventReference::Relation::before && e.time_s < anchor->time_s) found = e;  // the last one
    if (ref.relation == EventReference::Relation::after && e.time_s > anchor->time_s) return e;    // the first one
  }
  return found;
}

std::string found_text(const EventReference& ref, const Event& event) {
  char time[64];
  std::snprintf(time, sizeof time, "%.3f", event.time_s);
  return ref.text() + " (" + time + " s)";
}

std::vector<std::string> event_names(const std::vector<Event>& events) {
  std::vector<std::string> names;
  for (const Event& e : events)
    if (std::find(names.begin(), names.end(), e.name) == names.end()) names.push_back(e.name);
  return names;
}

}  // namespace kinelab::math
