#include "four_pane_settings.hpp"

#include <kinelab/error.hpp>
#include <kinelab/suggest.hpp>
#include <kinelab/value.hpp>

#include "picture_params.hpp"

namespace kinelab_four_pane {

using kinelab::ParamSpec;
using kinelab::Value;

std::vector<ParamSpec> four_pane_param_specs() {
  return {
      ParamSpec::any("at", "The instant drawn: a time in s, or an event with an optional offset in s "
                           "(takeoff, takeoff+0.04, takeoff#2, touchdown before takeoff: docs/config.md#event-times; "
                           "needs the events input)")
          .unit("s").required(),
      ParamSpec::number("phi_deg", "The free view (fourth pane) turned left-right about Y (paper eq. 1)")
          .unit("deg").range(-360, 360).def(45.0),
      ParamSpec::number("theta_deg", "The free view turned up-down about x (paper eq. 2)")
          .unit("deg").range(-90, 90).def(-45.0),
      ParamSpec::number("width_m", "Visible width of every pane (one scale for all four); default: fit the "
                                   "figure in every view")
          .unit("m").range(0.01, 1000),
      ParamSpec::any("zoom_centres", "The lab point (X, Y, Z) at each pane's centre, four in the panes' order "
                                     "(sagittal, frontal, transverse, free): [[X, Y, Z], ...]; needs width_m; "
                                     "default: each pane centred on the figure")
          .unit("m"),
      ParamSpec::string_list("trajectory", "Landmarks whose paths through every frame of the trial are drawn in "
                                           "every pane")
          .def(Value(Value::List{})),
      kinelab_draw::highlight_param_spec(),
      ParamSpec::number_list("size", "Image size [width, height]").unit("px").range(400, 8000)
          .def(Value(Value::List{Value(1600), Value(1200)})),
      ParamSpec::string("file", "PNG artifact name (ends in .png)").def("four_pane.png"),
      ParamSpec::boolean("svg", "Also write the picture as vector SVG, <file stem>.svg").def(false),
      ParamSpec::boolean("pdf", "Also write the picture as vector PDF, <file stem>.pdf (the SVG's content: lines and text stay vectors)").def(false),
      ParamSpec::string("title", "Title; default: the trial (points meta trial or source_file, else the stage id) and the views")
          .def(""),
  };
}

namespace {

// `zoom_centres`: four [X, Y, Z] lists of numbers.
std::array<Eigen::Vector3d, 4> parse_zoom_centres(const Value& v) {
  const char* shape = "expected four lab points [[X, Y, Z], [X, Y, Z], [X, Y, Z], [X, Y, Z]] in metres, one a pane";
  if (!v.is_list() || v.as_list().size() != 4) throw kinelab::ParamError("zoom_centres", shape);
  std::array<Eigen::Vector3d, 4> out;
  for (std::size_t k = 0; k < 4; ++k) {
    const Value& p = v.as_list()[k];
    if (!p.is_list() || p.as_list().size() != 3) throw kinelab::ParamError("zoom_centres", shape);
    for (Eigen::Index i = 0; i < 3; ++i) {
      const Value& x = p.as_list()[static_cast<std::size_t>(i)];
      if (!x.is_number()) throw kinelab::ParamError("zoom_centres", shape);
      out[k](i) = x.as_number();
    }
  }
  return out;
}

}  // namespace

FourPaneSettings parse_four_pane_settings(const kinelab::Params& params, const kinelab::BodyModel& model) {
  FourPaneSettings s;
  s.at = kinelab_draw::parse_time_bound(params, "at");
  s.phi_deg = params.number("phi_deg");
  s.theta_deg = params.number("theta_deg");
  if (params.has("width_m")) s.width_m = params.number("width_m");
  if (params.has("zoom_centres") && !params.value("zoom_centres").is_null()) {
    s.zoom_centres = parse_zoom_centres(params.value("zoom_centres"));
    if (!s.width_m) throw kinelab::ParamError("zoom_centres", "a zoom needs width_m (the visible width in m)");
  }
  s.trajectory = params.string_list("trajectory");
  for (const auto& l : s.trajectory)
    if (!model.has_landmark(l))
      throw kinelab::ParamError("trajectory", "landmark '" + l + "' is not in body model '" + model.name + "'" +
                                                  kinelab::did_you_mean(l, model.landmarks));
  s.highlight = kinelab_draw::parse_highlight(params, model);
  const auto size = kinelab_draw::parse_image_size(params);
  s.width_px = size.width_px;
  s.height_px = size.height_px;
  s.file = kinelab_draw::parse_png_file(params);
  s.svg = params.boolean("svg");
  s.pdf = params.boolean("pdf");
  s.title = params.string("title");
  return s;
}

}  // namespace kinelab_four_pane
