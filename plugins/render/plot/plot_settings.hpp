#pragma once
// The parameters of render.plot: their one declaration and the checked settings.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <kinelab/params.hpp>

#include "time_bound.hpp"

namespace kinelab_plot {

/// Everything render.plot draws with, checked.
struct PlotSettings {
  std::vector<std::string> series;             ///< the plotted series, by name
  std::string title;                           ///< empty: the trial and the series
  std::string x_label = "time (s)";            ///< x axis title
  std::string y_label;                         ///< empty: the series' names and units
  kinelab_draw::TimeBound from, to;            ///< the plotted window (unset: the whole trial)
  std::optional<std::pair<double, double>> y_range;  ///< fixed y axis (unset: fit the data)
  std::optional<std::vector<std::string>> events;    ///< marked events (unset: every event)
  int width_px = 1200, height_px = 700;        ///< image size
  std::string file = "plot.png";               ///< the PNG's artifact name
  bool svg = false;                            ///< also write <file stem>.svg
  bool pdf = false;                            ///< also write <file stem>.pdf
};

/// The declaration of every parameter (PluginInfo::params).
std::vector<kinelab::ParamSpec> plot_param_specs();

/// Builds the settings; throws kinelab::ParamError naming the parameter.
PlotSettings parse_plot_settings(const kinelab::Params& params);

}  // namespace kinelab_plot
