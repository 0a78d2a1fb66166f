#include "stick_settings.hpp"

#include <cmath>

#include <kinelab/error.hpp>
#include <kinelab/number_text.hpp>
#include <kinelab/value.hpp>

#include "picture_params.hpp"

namespace kinelab_stick {

using kinelab::ParamError;
using kinelab::ParamSpec;

std::string interval_text(double interval_s) {
  const double n = std::round(1.0 / interval_s);
  if (n >= 2 && std::abs(1.0 / interval_s - n) < 1e-9 * n) return "1/" + kinelab::number_text(n) + " s";
  return kinelab::number_text(interval_s) + " s";
}

std::vector<ParamSpec> stick_param_specs() {
  auto specs = kinelab_draw::view_and_window_param_specs();
  specs.push_back(ParamSpec::number("interval_s", "Time between drawn frames (the paper's 1/12 s)")
                      .unit("s").range(0.001, 60).def(1.0 / 12.0));
  for (auto& spec : kinelab_draw::zoom_and_picture_param_specs(
           {"Landmark the zoom centres on (its mean position over the drawn frames); needs zoom_width_m",
            "Landmarks whose paths are drawn through all frames of the window", 1600, 900}))
    specs.push_back(std::move(spec));
  specs.push_back(ParamSpec::choice("trajectory_over", "The frames the `trajectory` paths run through: the drawn "
                                                       "window (from..to) or the whole trial",
                                    {"window", "trial"})
                      .def("window"));
  specs.push_back(kinelab_draw::highlight_param_spec());
  specs.push_back(ParamSpec::string("file", "PNG artifact name (ends in .png)").def("stick.png"));
  specs.push_back(ParamSpec::boolean("svg", "Also write the picture as vector SVG, <file stem>.svg").def(false));
  specs.push_back(ParamSpec::boolean("pdf", "Also write the picture as vector PDF, <file stem>.pdf (the SVG's content: lines and text stay vectors)").def(false));
  specs.push_back(ParamSpec::string("title", "Title; default: the trial (points meta trial or source_file, else the "
                                             "stage id) and the view")
                      .def(""));
  return specs;
}

StickSettings parse_stick_settings(const kinelab::Params& params, const kinelab::BodyModel& model) {
  StickSettings s;
  static_cast<kinelab_draw::ViewSettings&>(s) = kinelab_draw::parse_view_settings(params, model);
  s.interval_s = params.number("interval_s");
  s.file = kinelab_draw::parse_png_file(params);
  s.svg = params.boolean("svg");
  s.pdf = params.boolean("pdf");
  s.trajectory_over_trial = params.string("trajectory_over") == "trial";
  s.highlight = kinelab_draw::parse_highlight(params, model);
  if (model.links.empty())
    throw kinelab::Error("render.stick draws the body model's stick links, and model '" + model.name + "' has none (links:)");
  return s;
}

}  // namespace kinelab_stick
