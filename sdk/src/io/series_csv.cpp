#include "kinelab/io/series_csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <set>

#include "kinelab/error.hpp"
#include "kinelab/io/csv_writer.hpp"
#include "kinelab/json.hpp"
#include "kinelab/number_text.hpp"

namespace kinelab::io {
namespace {

struct Span {
  std::int64_t first = 0;  // first frame
  std::int64_t last = 0;   // last frame (first - 1 when there are none)
};

Span frame_span(const std::vector<const SeriesSet*>& sets) {
  Span s{sets.front()->first_frame, sets.front()->first_frame + sets.front()->frames() - 1};
  for (const auto* set : sets) {
    s.first = std::min(s.first, set->first_frame);
    s.last = std::max(s.last, set->first_frame + set->frames() - 1);
  }
  return s;
}

void check_sets(const std::vector<const SeriesSet*>& sets) {
  if (sets.empty()) throw Error("write_series_csv: no series sets");
  std::set<std::string> names;
  for (const auto* set : sets) {
    if (!same_time_base(*sets.front(), *set))
      throw Error("write_series_csv: the series sets are not on one time base (fps " + kinelab::number_text(set->fps) +
                  " vs " + kinelab::number_text(sets.front()->fps) + ")");
    if (set->values.cols() != static_cast<Eigen::Index>(set->series.size()))
      throw Error("write_series_csv: a set has " + std::to_string(set->values.cols()) + " value columns for " +
                  std::to_string(set->series.size()) + " series");
    for (const auto& s : set->series)
      if (!names.insert(s.name).second) throw Error("write_series_csv: series '" + s.name + "' appears twice");
  }
}

std::string number_text(double v) {
  if (!std::isfinite(v)) return "null";
  std::string s;
  append_number(s, v);
  return s;
}

}  // namespace

bool same_time_base(const SeriesSet& a, const SeriesSet& b) {
  if (!(a.fps > 0.0) || !(b.fps > 0.0)) return false;
  if (std::fabs(a.fps - b.fps) > 1e-12 * std::max(a.fps, b.fps)) return false;
  // Time of b's first frame on a's base.
  const double t_on_a = a.t0_s + static_cast<double>(b.first_frame - a.first_frame) / a.fps;
  return std::fabs(t_on_a - b.t0_s) <= 1e-9;
}

void write_series_csv(std::ostream& out, const std::vector<const SeriesSet*>& sets, int decimals) {
  if (decimals > 15) throw Error("write_series_csv: decimals must be 0..15");
  check_sets(sets);
  const Span span = frame_span(sets);
  const SeriesSet& ref = *sets.front();
  CsvWriter csv(out);
  std::vector<std::string> header{"frame", "time_s"};
  for (const auto* set : sets)
    for (const auto& s : set->series) header.push_back(s.name);
  csv.header(header);
  std::string fixed;
  for (std::int64_t frame = span.first; frame <= span.last; ++frame) {
    csv.cell(frame);
    csv.cell(kinelab::time_text(ref.t0_s + static_cast<double>(frame - ref.first_frame) / ref.fps));
    for (const auto* set : sets) {
      const std::int64_t row = frame - set->first_frame;
      const bool inside = row >= 0 && row < set->frames();
      for (Eigen::Index c = 0; c < set->values.cols(); ++c) {
        if (!inside || std::isnan(set->values(row, c))) csv.empty_cell();
        else if (decimals >= 0) {
          fixed.clear();
          append_fixed(fixed, set->values(row, c), decimals);  // as export.csv's positions
          csv.cell(std::string_view(fixed));
        }
        else csv.cell(set->values(row, c));
      }
    }
    csv.end_row();
  }
  csv.finish();
}

void write_series_json(std::ostream& out, const std::vector<const SeriesSet*>& sets, const std::string& csv_file_name) {
  check_sets(sets);
  const Span span = frame_span(sets);
  const SeriesSet& ref = *sets.front();
  const double t0 = ref.t0_s + static_cast<double>(span.first - ref.first_frame) / ref.fps;
  out << "{\n  \"file\": " << json_string(csv_file_name) << ",\n  \"fps\": " << number_text(ref.fps)
      << ",\n  \"t0_s\": " << kinelab::time_text(t0) << ",\n  \"first_frame\": " << span.first
      << ",\n  \"frames\": " << (span.last - span.first + 1) << ",\n  \"columns\": [\n"
      << "    {\"name\": \"frame\", \"unit\": \"1\", \"description\": \"frame number on the capture's time base\"},\n"
      << "    {\"name\": \"time_s\", \"unit\": \"s\", \"description\": \"time of the frame\"}";
  for (const auto* set : sets)
    for (const auto& s : set->series)
      out << ",\n    {\"name\": " << json_string(s.name) << ", \"unit\": " << json_string(s.unit)
          << ", \"description\": " << json_string(s.description) << "}";
  out << "\n  ]\n}\n";
  if (!out) throw Error("series JSON output failed");
}

std::string json_string(const std::string& text) { return kinelab::json_quote(text); }

}  // namespace kinelab::io
