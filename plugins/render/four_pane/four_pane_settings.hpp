#pragma once
// The parameters of render.four_pane: their one declaration and the checked settings.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <kinelab/data/body_model.hpp>
#include <kinelab/params.hpp>
#include <kinelab/render/axonometric.hpp>

#include "highlight_links.hpp"
#include "time_bound.hpp"

namespace kinelab_four_pane {

/// Everything render.four_pane draws with, checked.
struct FourPaneSettings {
  kinelab_draw::TimeBound at;                 ///< the drawn instant (a time or an event)
  double phi_deg = 45.0, theta_deg = -45.0;   ///< the free view
  std::optional<double> width_m;              ///< every pane's visible width (unset: fit)
  std::optional<std::array<Eigen::Vector3d, 4>> zoom_centres;  ///< each pane's centre, lab m (unset: the figure's)
  std::vector<std::string> trajectory;        ///< landmarks whose paths through the trial are drawn
  std::vector<kinelab_draw::LinkName> highlight;  ///< links drawn thicker in the highlight colour
  int width_px = 1600, height_px = 1200;      ///< image size
  std::string file = "four_pane.png";         ///< the PNG's artifact name
  bool svg = false;                           ///< also write <file stem>.svg
  bool pdf = false;                           ///< also write <file stem>.pdf
  std::string title;                          ///< empty: trial and instant
};

/// The declaration of every parameter (PluginInfo::params).
std::vector<kinelab::ParamSpec> four_pane_param_specs();

/// Builds the settings; throws kinelab::ParamError naming the parameter (landmarks against
/// `model`, with did-you-mean).
FourPaneSettings parse_four_pane_settings(const kinelab::Params& params, const kinelab::BodyModel& model);

}  // namespace kinelab_four_pane
