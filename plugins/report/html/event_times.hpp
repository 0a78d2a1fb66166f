#pragma once
// Times a report's findings are checked at: seconds, or an event time of the SDK's grammar
// (kinelab/math/event_reference.hpp): "takeoff", "takeoff+0.4", "right:touchdown#2-0.05",
// "right:touchdown after takeoff".
//   label   the name the `event_labels` parameter gives one events input (in input order);
//           without it a plain name is looked for list by list, in input order, and a
//           before/after reference over every list's events merged in time order
//   #k      the k-th event of that name in the list (1-based, time order); default the first
//   ±s      seconds added to the event's time
#include <memory>
#include <string>
#include <vector>

#include <kinelab/data.hpp>
#include <kinelab/value.hpp>

namespace kinelab_report {

/// The events inputs with their labels.
class EventTimes {
 public:
  /// `labels[i]` names `lists[i]` (fewer labels than lists: the rest are unlabelled).
  EventTimes(std::vector<std::shared_ptr<const kinelab::EventList>> lists, std::vector<std::string> labels);
  /// A number (seconds) or an event expression, as above. Throws kinelab::DataError naming
  /// `where` (e.g. "findings[2].at") for an unknown label or event, or a malformed text.
  double resolve(const kinelab::Value& when, const std::string& where) const;
  /// Every event as "label:name#k" (or "name#k") with its time, for messages and the view.
  struct Named {
    std::string text;  ///< e.g. "right:touchdown#2"
    std::string name;  ///< the event's own name
    double time_s;
  };
  std::vector<Named> all() const;

 private:
  std::vector<std::shared_ptr<const kinelab::EventList>> lists_;
  std::vector<std::string> labels_;
};

}  // namespace kinelab_report
