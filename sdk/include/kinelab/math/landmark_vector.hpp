#pragma once
/// \file
/// Vectors between landmarks as metric plugins take them from a config: a segment name of
/// the body model, or a landmark pair `[from, to]` (the vector from `from` to `to`). A
/// segment name stands for the pair [proximal, distal], i.e. the vector from its proximal
/// to its distal landmark.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kinelab/data/body_model.hpp"
#include "kinelab/description.hpp"
#include "kinelab/data/points3d.hpp"
#include "kinelab/toolkit_export.hpp"
#include "kinelab/value.hpp"

namespace kinelab::math {

/// A vector named in a config.
struct LandmarkPair {
  std::string from;   ///< start landmark (a segment's proximal landmark)
  std::string to;     ///< end landmark (a segment's distal landmark)
  std::string label;  ///< "right_thigh" or "[right_hip, right_knee]", for messages and descriptions
  const Segment* segment = nullptr;  ///< the model's segment when given by name, else nullptr
};

/// Reads parameter `param` = a segment name of `model` or a list of two different landmark
/// names. Throws kinelab::ParamError(param, ...) when it is neither, when a segment name is
/// given without a body model (`model` null) or is not in it, or when a landmark is not in
/// the model (landmarks are only checked against a model when there is one).
KINELAB_TOOLKIT_EXPORT LandmarkPair parse_landmark_pair(const Value& value, const std::string& param, const BodyModel* model);

/// Throws kinelab::ParamError(param, ...) when `model` is not null and lacks `landmark`.
KINELAB_TOOLKIT_EXPORT void check_model_landmark(const std::string& landmark, const std::string& param,
                                             const BodyModel* model);

/// Column indices of `names` in `points`, in the same order. Throws kinelab::DataError
/// naming every landmark the points lack, and when a landmark has no position in any frame.
KINELAB_TOOLKIT_EXPORT std::vector<Eigen::Index> landmark_columns(const Points3D& points,
                                                              const std::vector<std::string>& names);

/// The vector from landmark column `from` to column `to` in frame `f`, metres; NaN when
/// either landmark is missing in that frame.
KINELAB_TOOLKIT_EXPORT Eigen::Vector3d pair_vector(const Points3D& points, Eigen::Index from, Eigen::Index to,
                                               Eigen::Index f);

/// For Stage::describe(): both landmarks of `pair` (parameter `param`) must be in `known`
/// (the input points' landmarks, nullopt when upstream cannot tell); throws the standard
/// ParamError with a did-you-mean otherwise (see require_known_name).
KINELAB_TOOLKIT_EXPORT void require_known_pair(const LandmarkPair& pair, const std::string& param,
                                               const std::optional<std::vector<std::string>>& known);

}  // namespace kinelab::math
