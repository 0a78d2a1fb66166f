#include "view_settings.hpp"

#include <kinelab/error.hpp>
#include <kinelab/number_text.hpp>
#include <kinelab/suggest.hpp>
#include <kinelab/value.hpp>

#include "picture_params.hpp"

namespace kinelab_draw {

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

std::vector<ParamSpec> view_and_window_param_specs() {
  return {
      ParamSpec::number("phi_deg", "Viewpoint turned left-right about Y (paper eq. 1); 0 is the runner's right side")
          .unit("deg").range(-360, 360).def(45.0),
      ParamSpec::number("theta_deg", "Viewpoint turned up-down about x (paper eq. 2)")
          .unit("deg").range(-90, 90).def(-45.0),
      ParamSpec::choice("plane", "A fixed plane instead of phi_deg/theta_deg (it overrides them)",
                        {"sagittal", "frontal", "transverse"}),
      ParamSpec::any("from", "Start: a time in s, or an event with an optional offset in s "
                             "(takeoff, takeoff-0.2, takeoff#2, touchdown before takeoff+0.1: docs/config.md#event-times; "
                             "needs the events input); default the first frame")
          .unit("s"),
      ParamSpec::any("to", "End, as `from`; default the last frame").unit("s"),
  };
}

std::vector<ParamSpec> zoom_and_picture_param_specs(const ViewParamDocs& docs) {
  return {
      ParamSpec::number_list("zoom_centre", "Lab point (X, Y, Z) at the picture's centre; needs zoom_width_m")
          .unit("m"),
      ParamSpec::string("follow", docs.follow),
      ParamSpec::number("zoom_width_m", "Visible width of the picture; default: fit every drawn frame")
          .unit("m").range(0.01, 1000),
      ParamSpec::string_list("trajectory", docs.trajectory).def(Value(Value::List{})),
      ParamSpec::number_list("size", "Image size [width, height]").unit("px").range(200, 8000)
          .def(Value(Value::List{Value(docs.width_px), Value(docs.height_px)})),
  };
}

ViewSettings parse_view_settings(const kinelab::Params& params, const kinelab::BodyModel& model) {
  ViewSettings s;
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
  s.from = parse_time_bound(params, "from");
  s.to = parse_time_bound(params, "to");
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

  const auto size = parse_image_size(params);
  s.width_px = size.width_px;
  s.height_px = size.height_px;
  s.title = params.string("title");
  return s;
}

void require_view_landmarks(const ViewSettings& settings, const kinelab::InputDescriptions& inputs,
                            const std::string& points_port) {
  const auto known = inputs.landmarks(points_port);
  if (!settings.follow.empty()) kinelab::require_known_name("landmark", settings.follow, known, "follow");
  for (const auto& l : settings.trajectory) kinelab::require_known_name("landmark", l, known, "trajectory");
}

}  // namespace kinelab_draw
