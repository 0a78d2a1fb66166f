#include "view_direction.hpp"

#include <kinelab/math/rotation.hpp>

namespace kinelab_projected_angle {

ViewDirection parse_view(const kinelab::Value& value, const kinelab::BodyModel* model) {
  ViewDirection view;
  view.label = value.to_text();
  if (value.is_string()) {
    std::string text = value.as_string();
    const bool negative = !text.empty() && text.front() == '-';
    if (negative) text.erase(0, 1);
    if (const auto axis = kinelab::math::parse_axis(text)) {
      view.fixed = (negative ? -1.0 : 1.0) * kinelab::math::unit_vector(*axis);
      return view;
    }
    if (negative)
      throw kinelab::ParamError("view", "'" + value.as_string() + "' is not a lab axis; use X, Y, Z, -X, -Y or -Z");
  }
  if (value.is_list() && value.as_list().size() == 3) {
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      const auto& c = value.as_list()[static_cast<std::size_t>(i)];
      if (!c.is_number())
        throw kinelab::ParamError("view", "a view vector needs three numbers [x, y, z], got " + value.to_text());
      v[i] = c.as_number();
    }
    if (!v.allFinite() || v.norm() == 0.0)
      throw kinelab::ParamError("view", "the view vector " + value.to_text() + " must be finite and non-zero");
    view.fixed = v;
    return view;
  }
  if (!value.is_string() && !value.is_list())
    throw kinelab::ParamError("view", "expected a lab axis (X, Y, Z, -X, -Y, -Z), a vector [x, y, z], a landmark "
                                      "pair [from, to] or a segment name, got " + value.to_text());
  view.pair = kinelab::math::parse_landmark_pair(value, "view", model);
  view.label = view.pair->label;
  return view;
}

}  // namespace kinelab_projected_angle
