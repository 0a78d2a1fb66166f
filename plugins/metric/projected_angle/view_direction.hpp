#pragma once
// The `view` parameter of metric.projected_angle: a fixed vector, a fixed lab axis, or a
// vector between landmarks (segment name or landmark pair).
#include <optional>
#include <string>

#include <Eigen/Core>

#include <kinelab/kinelab.hpp>
#include <kinelab/math/landmark_vector.hpp>

namespace kinelab_projected_angle {

/// A direction to look along: fixed in the lab, or from landmarks in every frame.
struct ViewDirection {
  std::optional<Eigen::Vector3d> fixed;        ///< a fixed lab vector (an axis or [x, y, z])
  std::optional<kinelab::math::LandmarkPair> pair;  ///< otherwise: from landmarks
  std::string label;                           ///< as written, for messages and descriptions
};

/// Reads `view`: "X", "Y", "Z" or "-X", "-Y", "-Z" (a lab axis), a list of three numbers
/// (a fixed vector), a landmark pair [from, to] or a segment name. Throws ParamError("view").
ViewDirection parse_view(const kinelab::Value& value, const kinelab::BodyModel* model);

}  // namespace kinelab_projected_angle
