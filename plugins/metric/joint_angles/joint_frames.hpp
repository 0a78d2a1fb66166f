#pragma once
// Pelvis, femur and tibia frames for the joint coordinate system, from the landmarks
// metric.joint_angles has (ISB axes: x anterior, y superior along the segment, z right).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <kinelab/data/points3d.hpp>
#include <kinelab/math/segment_frame.hpp>

namespace kinelab_joint_angles {

/// Which joint, which side.
enum class Joint { invalid = 0, hip, knee };
enum class Side { invalid = 0, right, left };

/// Landmark names by role ("hip", "knee", "ankle", "toe", "other_hip", "shoulder",
/// "other_shoulder", and optionally "knee_lateral", "knee_medial", "ankle_lateral",
/// "ankle_medial").
using RoleMap = std::map<std::string, std::string>;

/// All roles, for validation and docs.
const std::vector<std::string>& all_roles();
/// The stock hurdler model's names for `side`: hip -> right_hip, other_hip -> left_hip, ...
RoleMap default_roles(Side side);
/// The roles `joint` uses given which optional ones are set (e.g. "ankle" only without condyles).
std::vector<std::string> roles_used(Joint joint, const RoleMap& roles);

/// Landmark columns by role, resolved against a Points3D.
using RoleColumns = std::map<std::string, Eigen::Index>;

/// The proximal and distal frames of `joint` in frame `f`; each has status ok or says why not.
/// Missing landmarks give nothing (std::nullopt).
struct JointFrames {
  kinelab::math::SegmentFrameResult proximal;  ///< pelvis (hip) or femur (knee)
  kinelab::math::SegmentFrameResult distal;    ///< femur (hip) or tibia (knee)
};
std::optional<JointFrames> joint_frames(const kinelab::Points3D& points, const RoleColumns& columns, Joint joint,
                                        Side side, Eigen::Index f, double parallel_threshold_rad);

}  // namespace kinelab_joint_angles
