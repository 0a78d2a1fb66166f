#include "stick_settings.hpp"

#include <cmath>

#include <kinelab/error.hpp>
#include <kinelab/number_text.hpp>
#include <kinelab/suggest.hpp>
#include <kinelab/value.hpp>

#include "picture_params.hpp"

namespace kinelab_stick {

using kinelab::ParamError;
using kinelab::ParamSpec;
using kinelab::Value;

namespace {

void require_landmark(const kinelab::BodyModel& model, const std::string& name, const std::string& param) {
  if (model.has_landmark(name)) return;
  throw ParamError(param, "landmark '" + name + "' is not in body model '" + model.name + "'" +
                              kinelab::did_you_mean(name, model.landmarks));
}

}  // namespace

std::string interval_text(double interval_s) {
  const double n = std::round(1.0 / interval_s);
  if (n >= 2 && std::abs(1.0 / interval_s - n) < 1e-9 * n) return "1/" + kinelab::number_text(n) + " s";
  return kinelab::number_text(interval_s) + " s";
}

std::vector<ParamSpec> stick_param_specs() {
  return {
      ParamSpec::number("phi_deg", "Viewpoint turned left-right about Y (paper eq. 1); 0 is the runner's right side")
          .unit("deg").range(-360, 360).def(45.0),
      ParamSpec::number("theta_deg", "Viewpoint turned up-down about x (paper eq. 2)")
          .unit("deg").range(-90, 90).def(-45.0),
      ParamSpec::choice("plane", "A fixed plane instead of phi_deg/theta_deg (it overrides them)",
                        {"sagittal", "frontal", "transverse"}),
      ParamSpec::number("interval_s", "Time between drawn frames (the paper's 1/12 s)")
          .unit("s").range(0.001, 60).def(1.0 / 12.0),
      ParamSpec::any("from", "Start: a time in s, or an event name with an optional offset in s "
                             "(takeoff, takeoff-0.2; needs the events input); default the first frame")
          .unit("s"),
      ParamSpec::any("to", "End, as `from`; default the last frame").unit("s"),
      ParamSpec::number_list("zoom_centre", "Lab point (X, Y, Z) at the picture's centre; needs zoom_width_m")
          .unit("m"),
      ParamSpec::string("follow", "Landmark the zoom centres on (its mean position over the drawn frames); "
                                  "needs zoom_width_m"),
      ParamSpec::number("zoom_width_m", "Visible width of the picture; default: fit every drawn frame")
          .unit("m").range(0.01, 1000),
      ParamSpec::string_list("trajectory", "Landmarks whose paths are drawn through all frames of the window")
          .def(Value(Value::List{})),
      ParamSpec::number_list("size", "Image size [width, height]").unit("px").range(200, 8000)
          .def(Value(Value::List{Value(1600), Value(900)})),
      ParamSpec::string("file", "PNG artifact name (ends in .png)").def("stick.png"),
      ParamSpec::boolean("svg", "Also write the picture as vector SVG, <file stem>.svg").def(false),
      ParamSpec::string("title", "Title; default: the trial (points meta trial or source_file) and the view")
          .def(""),
  };
}

StickSettings parse_stick_settings(const kinelab::Params& params, const kinelab::BodyModel& model) {
  StickSettings s;
  if (params.has("plane")) {
    const auto plane = kinelab::render::plane_from_name(params.string("plane"));
    s.plane = plane;
    s.view = kinelab::render::plane_view(*plane);  // the choice was checked by the host
    s.view_label = params.string("plane") + " plane";
  } else {
    const double phi = params.number("phi_deg"), theta = params.number("theta_deg");
    s.view = kinelab::render::View::from_degrees(phi, theta);
    s.view_label = "φ = " + kinelab::number_text(phi) + "°, θ = " + kinelab::number_text(theta) + "°";
  }
  s.interval_s = params.number("interval_s");
  s.from = kinelab_draw::parse_time_bound(params, "from");
  s.to = kinelab_draw::parse_time_bound(params, "to");
  if (s.from.time_s && s.to.time_s && *s.from.time_s > *s.to.time_s)
    throw ParamError("from", "from (" + s.from.text("") + ") is after to (" + s.to.text("") + ")");
  if (s.from.event.size() && s.from.event == s.to.event && s.from.offset_s > s.to.offset_s)
    throw ParamError("from", "from (" + s.from.text("") + ") is after to (" + s.to.text("") + ")");

  if (params.has("zoom_centre")) {
    const auto c = params.number_list("zoom_centre");
    if (c.size() != 3) throw ParamError("zoom_centre", "expected 3 numbers [X, Y, Z] in metres, got " +
                                                           std::to_string(c.size()));
    s.zoom_centre_m = Eigen::Vector3d(c[0], c[1], c[2]);
  }
  if (params.has("follow")) {
    s.follow = params.string("follow");
    require_landmark(model, s.follow, "follow");
    if (s.zoom_centre_m) throw ParamError("follow", "give either follow or zoom_centre, not both");
  }
  if (params.has("zoom_width_m")) s.zoom_width_m = params.number("zoom_width_m");
  if ((s.zoom_centre_m || !s.follow.empty()) && !s.zoom_width_m)
    throw ParamError(s.zoom_centre_m ? "zoom_centre" : "follow", "a zoom needs zoom_width_m (the visible width in m)");
  s.trajectory = params.string_list("trajectory");
  for (const auto& l : s.trajectory) require_landmark(model, l, "trajectory");

  const auto size = kinelab_draw::parse_image_size(params);
  s.width_px = size.width_px;
  s.height_px = size.height_px;
  s.file = kinelab_draw::parse_png_file(params);
  s.svg = params.boolean("svg");
  s.title = params.string("title");
  if (model.links.empty())
    throw kinelab::Error("render.stick draws the body model's stick links, and model '" + model.name + "' has none (links:)");
  return s;
}

}  // namespace kinelab_stick
