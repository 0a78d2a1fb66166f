// filter.butterworth: zero-lag Butterworth low-pass of 3D trajectories and series, with the
// fixed cutoff or one chosen per landmark / series by Winter's residual analysis.
#include "butterworth_stage.hpp"

#include <kinelab/description.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include <kinelab/math/butterworth.hpp>

#include "cutoff_choice.hpp"

namespace kinelab_filter {
namespace {

using kinelab::math::ButterworthDesign;
using kinelab::math::FiltfiltStats;

std::string hz_text(double hz) {
  std::ostringstream os;
  os.precision(4);
  os << hz << " Hz";
  return os.str();
}

// Totals over all channels for the log.
struct FilterTotals {
  int runs = 0;
  int short_runs = 0;
  int missing = 0;
  void add(const FiltfiltStats& s) {
    runs += s.runs;
    short_runs += s.short_runs;
    missing += s.missing;
  }
};

class ChannelFilter {
 public:
  ChannelFilter(const ButterworthSettings& settings, double fps, const std::string& what)
      : settings_(settings), fps_(fps) {
    if (!(std::isfinite(fps) && fps > 0.0))
      throw kinelab::DataError(what + " has no frame rate (fps " + kinelab::number_text(fps) +
                               "); the filter needs the sample rate");
    if (settings.mode == CutoffMode::fixed) {
      if (!(settings.cutoff_hz < fps / 2.0))
        throw kinelab::DataError("cutoff_hz " + hz_text(settings.cutoff_hz) +
                                 " is not below the Nyquist frequency " + hz_text(fps / 2.0) + " of " + what +
                                 " (fps " + kinelab::number_text(fps) + "); lower cutoff_hz");
      fixed_ = kinelab::math::design_zero_lag_butterworth(settings.total_order, settings.cutoff_hz, fps);
    }
  }

  // Chooses the cutoff of the group `name` and filters its channels in place.
  CutoffChoice filter(const std::string& name, const std::string& unit, std::vector<Eigen::VectorXd>& channels,
                      FilterTotals& totals) const {
    CutoffChoice choice;
    if (settings_.mode == CutoffMode::automatic) {
      choice = choose_cutoff_by_residuals(name, unit, channels, fps_, settings_.auto_options);
    } else {
      choice = {name, settings_.cutoff_hz, 0.0, unit, 0, "fixed"};
      for (Eigen::Index i = 0; i < channels.front().size(); ++i)
        if (std::isfinite(channels.front()[i])) ++choice.samples;
      if (choice.samples == 0) {
        choice.cutoff_hz.reset();
        choice.note = "all missing";
      }
    }
    if (!choice.cutoff_hz) return choice;
    const ButterworthDesign design =
        fixed_ ? *fixed_ : kinelab::math::design_zero_lag_butterworth(settings_.total_order, *choice.cutoff_hz, fps_);
    for (Eigen::VectorXd& c : channels) {
      FiltfiltStats stats;
      c = kinelab::math::filtfilt(design, c, &stats);
      totals.add(stats);
    }
    return choice;
  }

 private:
  const ButterworthSettings& settings_;
  double fps_;
  std::optional<ButterworthDesign> fixed_;
};

std::shared_ptr<kinelab::Points3D> filter_points(const kinelab::Points3D& in, const ChannelFilter& filter,
                                                 std::vector<CutoffChoice>& choices, FilterTotals& totals,
                                                 std::vector<std::string>& all_missing, kinelab::StageContext& ctx) {
  auto out = std::make_shared<kinelab::Points3D>(in);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Index frames = in.frames();
  for (Eigen::Index l = 0; l < in.landmark_count(); ++l) {
    // X, Y, Z of one landmark; a frame where any coordinate is missing is missing in all three.
    std::vector<Eigen::VectorXd> xyz(3, Eigen::VectorXd(frames));
    for (Eigen::Index f = 0; f < frames; ++f) {
      const auto p = in.at(f, l);
      const bool present = p.allFinite();
      for (int k = 0; k < 3; ++k) xyz[static_cast<std::size_t>(k)][f] = present ? p[k] : nan;
    }
    const std::string& name = in.landmarks[static_cast<std::size_t>(l)];
    CutoffChoice choice = filter.filter(name, "m", xyz, totals);
    if (!choice.cutoff_hz) all_missing.push_back(name);
    for (Eigen::Index f = 0; f < frames; ++f)
      for (int k = 0; k < 3; ++k) out->xyz_m(f, 3 * l + k) = xyz[static_cast<std::size_t>(k)][f];
    choices.push_back(std::move(choice));
    ctx.progress(static_cast<double>(l + 1) / static_cast<double>(in.landmark_count()), "filtered " + name);
    if (ctx.stop_requested()) throw kinelab::Error("filter.butterworth stopped at the user's request");
  }
  return out;
}

std::shared_ptr<kinelab::SeriesSet> filter_series(const kinelab::SeriesSet& in, const ButterworthSettings& settings,
                                                  const ChannelFilter& filter, std::vector<CutoffChoice>& choices,
                                                  FilterTotals& totals, std::vector<std::string>& all_missing) {
  for (const std::string& wanted : settings.series_names)
    if (!in.index(wanted))
      throw kinelab::DataError("series '" + wanted + "' (param series_names) is not among the input series");
  auto out = std::make_shared<kinelab::SeriesSet>(in);
  for (Eigen::Index s = 0; s < static_cast<Eigen::Index>(in.series.size()); ++s) {
    const kinelab::SeriesInfo& info = in.series[static_cast<std::size_t>(s)];
    if (!settings.series_names.empty() &&
        std::find(settings.series_names.begin(), settings.series_names.end(), info.name) == settings.series_names.end())
      continue;
    std::vector<Eigen::VectorXd> channel{in.values.col(s)};
    CutoffChoice choice = filter.filter(info.name, info.unit, channel, totals);
    if (!choice.cutoff_hz) all_missing.push_back(info.name);
    out->values.col(s) = channel.front();
    choices.push_back(std::move(choice));
  }
  return out;
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

kinelab::Outputs ButterworthStage::run(const kinelab::Inputs& inputs, kinelab::StageContext& ctx) {
  const auto points = inputs.optional<kinelab::Points3D>("points");
  const auto series = inputs.optional<kinelab::SeriesSet>("series");
  if (!points && !series)
    throw kinelab::DataError("filter.butterworth received neither 3D points nor series; list a stage that "
                             "outputs Points3D or Series under inputs:");

  std::vector<CutoffChoice> choices;
  std::vector<std::string> all_missing;
  FilterTotals totals;
  kinelab::Outputs outputs;
  std::ostringstream summary;
  summary << "zero-lag Butterworth, total order " << settings_.total_order << " (" << settings_.total_order / 2
          << " per pass, forwards and backwards)";
  if (points) {
    const ChannelFilter filter(settings_, points->fps, "the 3D points");
    outputs.add("points", filter_points(*points, filter, choices, totals, all_missing, ctx));
    summary << "; " << points->landmark_count() << " landmarks over " << points->frames() << " frames";
  }
  if (series) {
    const ChannelFilter filter(settings_, series->fps, "the series");
    outputs.add("series", filter_series(*series, settings_, filter, choices, totals, all_missing));
    summary << "; " << series->series.size() << " series over " << series->frames() << " frames";
  }
  if (settings_.mode == CutoffMode::fixed) {
    const auto d = kinelab::math::design_zero_lag_butterworth(settings_.total_order, settings_.cutoff_hz,
                                                              points ? points->fps : series->fps);
    summary << "; cutoff " << hz_text(d.cutoff_hz) << " (-3 dB of the zero-lag filter; each pass designed at "
            << hz_text(d.pass_cutoff_hz) << ", correction C = " << d.correction << ")";
  }
  summary << "; " << totals.runs << " runs of present samples over all coordinates/series, " << totals.missing
          << " missing samples left missing";
  ctx.log().info(summary.str());
  if (totals.short_runs > 0)
    ctx.log().warn(std::to_string(totals.short_runs) +
                   " runs are too short for the full reflection pad and were padded with their length - 1 "
                   "samples (end effects are larger there)");
  if (!all_missing.empty()) ctx.log().warn("all samples missing, left missing: " + join(all_missing));

  if (settings_.mode == CutoffMode::automatic) {
    for (const CutoffChoice& c : choices)
      if (c.cutoff_hz)
        ctx.log().info("residual analysis: '" + c.channel + "' cutoff " + hz_text(*c.cutoff_hz) + " (noise RMS " +
                       kinelab::number_text(c.noise_rms) + " " + c.unit + ")");
    ctx.write_artifact(ctx.stage_id() + "_cutoffs.csv",
                       "cutoff chosen per landmark/series by Winter's residual analysis",
                       [&](std::ostream& os) { write_cutoff_csv(os, choices); });
  }
  return outputs;
}

kinelab::OutputDescriptions ButterworthStage::describe(const kinelab::InputDescriptions& inputs) const {
  const auto known = inputs.series_names("series");
  for (const auto& name : settings_.series_names) kinelab::require_known_name("series", name, known, "series_names");
  return kinelab::OutputDescriptions::same_as(inputs, {"points", "series"});
}

}  // namespace kinelab_filter
