#pragma once
// The parameters of render.stick: their one declaration and the checked settings a stage
// draws with.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <kinelab/data/body_model.hpp>
#include <kinelab/params.hpp>
#include <kinelab/render/axonometric.hpp>

#include "highlight_links.hpp"
#include "time_bound.hpp"
#include "view_settings.hpp"

namespace kinelab_stick {

/// A `from`/`to` bound: a time or an event with an offset (shared with the other renderers).
using kinelab_draw::TimeBound;

/// Everything render.stick draws with, checked: the shared view settings and its own.
struct StickSettings : kinelab_draw::ViewSettings {
  double interval_s = 1.0 / 12;   ///< time between drawn frames, s
  std::string file = "stick.png";  ///< the PNG's artifact name
  bool svg = false;                ///< also write <file stem>.svg (vector)
  bool pdf = false;                ///< also write <file stem>.pdf (vector)
  bool trajectory_over_trial = false;  ///< paths through every frame of the trial, not the window
  std::vector<kinelab_draw::LinkName> highlight;  ///< links drawn thicker in the highlight colour
};

/// An interval for people: "1/12 s" when it is 1/n s, else its shortest text ("0.04 s").
std::string interval_text(double interval_s);

/// The declaration of every parameter (PluginInfo::params).
std::vector<kinelab::ParamSpec> stick_param_specs();

/// Checks what the declaration cannot express and builds the settings. Throws
/// kinelab::ParamError naming the parameter (landmarks against `model`, with did-you-mean).
StickSettings parse_stick_settings(const kinelab::Params& params, const kinelab::BodyModel& model);

}  // namespace kinelab_stick
