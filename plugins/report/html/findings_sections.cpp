#include "findings_sections.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <kinelab/error.hpp>
#include <kinelab/number_text.hpp>

#include "number_format.hpp"
#include "svg_chart.hpp"

namespace kinelab_report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};

struct MinMax {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  double range() const { return hi >= lo ? hi - lo : kNaN; }
};

ChartLine line_of(const SeriesRef& s, const std::string& label, const char* colour) {
  ChartLine l{label, colour, {}, {}};
  for (Eigen::Index f = 0; f < s.set->frames(); ++f) {
    l.time_s.push_back(s.set->time_s(f));
    l.value.push_back(s.set->values(f, s.column));
  }
  return l;
}

std::vector<ChartMark> marks_of(const EventTimes& events) {
  std::vector<ChartMark> out;
  for (const auto& e : events.all()) out.push_back({e.name, e.time_s});  // the chart shows when; the name says what
  return out;
}

}  // namespace

double wrapped_difference_deg(double theta_deg, double phi_deg) {
  double d = std::fmod(theta_deg - phi_deg, 360.0);
  if (d <= -180.0) d += 360.0;
  if (d > 180.0) d -= 360.0;
  return d;
}

GimbalSpec read_gimbal(const kinelab::Value& m) {
  if (!m.is_map()) throw kinelab::ParamError("gimbal", "expected a map {euler: [theta, psi, phi], cardan: [...], from, to}");
  GimbalSpec g;
  const kinelab::Value* euler = m.find("euler");
  if (!euler || !euler->is_list() || euler->as_list().size() != 3)
    throw kinelab::ParamError("gimbal", "'euler' must list the three Euler series: [theta, psi, phi]");
  std::vector<std::string> names;
  for (const auto& e : euler->as_list()) {
    if (!e.is_string()) throw kinelab::ParamError("gimbal", "'euler' entries must be series names");
    names.push_back(e.as_string());
  }
  g.theta = names[0], g.psi = names[1], g.phi = names[2];
  if (const kinelab::Value* c = m.find("cardan")) {
    if (!c->is_list()) throw kinelab::ParamError("gimbal", "'cardan' must list series names");
    for (const auto& e : c->as_list()) {
      if (!e.is_string()) throw kinelab::ParamError("gimbal", "'cardan' entries must be series names");
      g.cardan.push_back(e.as_string());
    }
  }
  for (const char* key : {"from", "to"}) {
    const kinelab::Value* v = m.find(key);
    if (!v || !(v->is_number() || v->is_string()))
      throw kinelab::ParamError("gimbal", std::string("'") + key + "' must be a time in s or an event");
    (std::string(key) == "from" ? g.from : g.to) = *v;
  }
  if (const kinelab::Value* near = m.find("near_deg")) {
    if (!near->is_number() || !(near->as_number() > 0 && near->as_number() < 90))
      throw kinelab::ParamError("gimbal", "'near_deg' must be a number of degrees in (0, 90)");
    g.near_deg = near->as_number();
  }
  for (const auto& [key, v] : m.as_map())
    if (key != "euler" && key != "cardan" && key != "from" && key != "to" && key != "near_deg")
      throw kinelab::ParamError("gimbal", "unknown key '" + key + "' (euler, cardan, from, to, near_deg)");
  return g;
}

Section findings_section(const std::vector<FindingResult>& results) {
  Section s{"findings", "The paper's findings", {}, {}, {}};
  s.paragraphs.push_back("Each statement beside the value kinelab measured in this run, and whether it holds.");
  Table t{"", {"statement", "angles", "kinelab", "the statement says", "holds", "how it was checked"}, {}};
  for (const auto& r : results)
    t.rows.push_back({r.spec->statement, r.spec->view.empty() ? "—" : r.spec->view, r.measured, r.expected,
                      r.holds ? "yes" : "no", r.how});
  s.tables.push_back(std::move(t));
  return s;
}

Section gimbal_section(const GimbalSpec& g, const SeriesLookup& series, const EventTimes& events,
                       const std::vector<FindingResult>& results) {
  Section s{"gimbal", "Why the thigh's Euler angles swing: gimbal lock", {}, {}, {}};
  const SeriesRef theta = series.find(g.theta, "gimbal.euler"), psi = series.find(g.psi, "gimbal.euler"),
                  phi = series.find(g.phi, "gimbal.euler");
  const double t0 = events.resolve(g.from, "gimbal.from"), t1 = events.resolve(g.to, "gimbal.to");
  MinMax psi_mm, theta_mm, phi_mm, diff_mm;
  double largest_jump = 0.0, largest_diff_jump = 0.0, prev_theta = kNaN, prev_diff = kNaN;
  for (Eigen::Index f = 0; f < theta.set->frames(); ++f) {
    const double t = theta.set->time_s(f);
    if (t < t0 - 1e-9 || t > t1 + 1e-9) continue;
    const double th = theta.set->values(f, theta.column), ph = value_at(phi, t), ps = value_at(psi, t);
    const double d = wrapped_difference_deg(th, ph);
    psi_mm.add(ps), theta_mm.add(th), phi_mm.add(ph), diff_mm.add(d);
    if (std::isfinite(prev_theta) && std::isfinite(th))
      largest_jump = std::max(largest_jump, std::abs(std::remainder(th - prev_theta, 360.0)));
    if (std::isfinite(prev_diff) && std::isfinite(d))
      largest_diff_jump = std::max(largest_diff_jump, std::abs(wrapped_difference_deg(d, prev_diff)));
    prev_theta = th, prev_diff = d;
  }
  // Near the lock (Ψ within `near_deg` of 180°) over the whole trial: the mean step between
  // consecutive samples of Θ, Φ and Θ − Φ (angle steps wrapped to ±180°).
  double step_theta = 0.0, step_phi = 0.0, step_diff = 0.0;
  int near_steps = 0, near_samples = 0;
  for (Eigen::Index f = 0; f < theta.set->frames(); ++f) {
    const double t = theta.set->time_s(f);
    if (std::abs(value_at(psi, t)) >= 180.0 - g.near_deg) ++near_samples;
    if (f == 0) continue;
    const double tp = theta.set->time_s(f - 1);
    if (!(std::abs(value_at(psi, t)) >= 180.0 - g.near_deg && std::abs(value_at(psi, tp)) >= 180.0 - g.near_deg)) continue;
    const double th1 = theta.set->values(f, theta.column), th0 = theta.set->values(f - 1, theta.column);
    const double ph1 = value_at(phi, t), ph0 = value_at(phi, tp);
    if (!std::isfinite(th1 + th0 + ph1 + ph0)) continue;
    step_theta += std::abs(std::remainder(th1 - th0, 360.0));
    step_phi += std::abs(std::remainder(ph1 - ph0, 360.0));
    step_diff += std::abs(wrapped_difference_deg(th1 - ph1, th0 - ph0));
    ++near_steps;
  }
  const std::string window = "from " + format_number(t0, 3) + " s to " + format_number(t1, 3) + " s";
  s.paragraphs.push_back(
      "The paper describes a segment by three turns: Θ about the lab's X axis, then Ψ about the turned Y axis, then Φ "
      "about the segment's own x axis (the X–Y–x sequence). When Ψ is near 180°, the last turn is about nearly the same "
      "line as the first, only reversed. Turning by Θ and then back by Φ about one line gives the same position for "
      "every pair with the same difference Θ − Φ, so the position fixes Θ − Φ but not Θ and Φ apart. Near that point a "
      "little noise in the landmarks moves Θ and Φ a long way in opposite directions. This is gimbal lock: it is a "
      "property of the angle sequence, not of the motion.");
  std::string near_text;
  if (near_steps > 0) {
    const double n = near_steps;
    near_text = "Over the whole trial Ψ is within " + format_with_unit(g.near_deg, "deg") + " of 180° in " +
                std::to_string(near_samples) + " of " + std::to_string(theta.set->frames()) +
                " samples; there Θ moves on average " + format_with_unit(step_theta / n, "deg") +
                " from one sample to the next and Φ " + format_with_unit(step_phi / n, "deg") +
                ", while Θ − Φ moves only " + format_with_unit(step_diff / n, "deg") + ". ";
  } else {
    near_text = "Ψ never comes within " + format_with_unit(g.near_deg, "deg") + " of 180° in this trial. ";
  }
  s.paragraphs.push_back(near_text + "Between the events of the window (" + window + "), Ψ (" + g.psi +
                         ") lies between " + format_with_unit(psi_mm.lo, "deg") + " and " +
                         format_with_unit(psi_mm.hi, "deg") + "; Θ (" + g.theta + ") ranges over " +
                         format_with_unit(theta_mm.range(), "deg") + " and Φ (" + g.phi + ") over " +
                         format_with_unit(phi_mm.range(), "deg") + " (steps up to " +
                         format_with_unit(largest_jump, "deg") + " for Θ), Θ − Φ over " +
                         format_with_unit(diff_mm.range(), "deg") + " (steps up to " +
                         format_with_unit(largest_diff_jump, "deg") +
                         "). Read Θ and Φ of this sequence near Ψ = 180° as one angle, Θ − Φ; for what the thigh did, "
                         "read the Cardan (joint coordinate system) angles.");
  ChartLine diff{"Θ − Φ", kColours[3], {}, {}};
  for (Eigen::Index f = 0; f < theta.set->frames(); ++f) {
    const double t = theta.set->time_s(f);
    diff.time_s.push_back(t);
    diff.value.push_back(wrapped_difference_deg(theta.set->values(f, theta.column), value_at(phi, t)));
  }
  const auto marks = marks_of(events);
  // The whole trial: the swings near the lock happen outside the window too.
  const double first = theta.set->time_s(0), last = theta.set->time_s(std::max<Eigen::Index>(theta.set->frames() - 1, 1));
  const std::string euler_svg =
      line_chart_svg("X–Y–x Euler angles (the paper's sequence)", "angle (deg)",
                     {line_of(theta, "Θ " + g.theta, kColours[0]), line_of(psi, "Ψ " + g.psi, kColours[1]),
                      line_of(phi, "Φ " + g.phi, kColours[2]), diff},
                     marks, first, last);
  std::string cardan_svg;
  if (!g.cardan.empty()) {
    std::vector<ChartLine> lines;
    for (std::size_t k = 0; k < g.cardan.size(); ++k)
      lines.push_back(line_of(series.find(g.cardan[k], "gimbal.cardan"), g.cardan[k], kColours[k % 5]));
    cardan_svg = line_chart_svg("Cardan angles (ISB joint coordinate system)", "angle (deg)", lines, marks, first,
                                last);
    s.paragraphs.push_back("Beside the Euler angles, the Cardan view of the same motion (" +
                           [&] {
                             std::string n;
                             for (const auto& c : g.cardan) n += (n.empty() ? "" : ", ") + c;
                             return n;
                           }() +
                           "): flexion, ab/adduction and rotation each about an axis a coach can point at, smooth "
                           "where the Euler angles swing.");
  } else {
    cardan_svg = "<p>No Cardan series is connected (gimbal.cardan): add a metric.joint_angles stage to see the same "
                 "motion without gimbal lock.</p>";
  }
  s.charts.push_back({euler_svg, cardan_svg});
  Table t{"Which statements hold under each convention", {"angles", "statement", "holds"}, {}};
  for (const auto& r : results)
    if (!r.spec->view.empty()) t.rows.push_back({r.spec->view, r.spec->statement, r.holds ? "yes" : "no"});
  if (!t.rows.empty()) s.tables.push_back(std::move(t));
  return s;
}

}  // namespace kinelab_report
