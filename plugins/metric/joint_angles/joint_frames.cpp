#include "joint_frames.hpp"

#include <Eigen/Geometry>

namespace kinelab_joint_angles {

namespace km = kinelab::math;

const std::vector<std::string>& all_roles() {
  static const std::vector<std::string> roles{"hip",      "knee",           "ankle",        "toe",
                                              "other_hip", "shoulder",      "other_shoulder", "knee_lateral",
                                              "knee_medial", "ankle_lateral", "ankle_medial"};
  return roles;
}

RoleMap default_roles(Side side) {
  const std::string s = side == Side::right ? "right_" : "left_";
  const std::string o = side == Side::right ? "left_" : "right_";
  return {{"hip", s + "hip"},           {"knee", s + "knee"},         {"ankle", s + "ankle"},
          {"toe", s + "toe"},           {"other_hip", o + "hip"},     {"shoulder", s + "shoulder"},
          {"other_shoulder", o + "shoulder"}};
}

std::vector<std::string> roles_used(Joint joint, const RoleMap& roles) {
  const bool condyles = roles.count("knee_lateral") != 0;
  const bool malleoli = roles.count("ankle_lateral") != 0;
  std::vector<std::string> used{"hip"};
  if (condyles) {
    used.insert(used.end(), {"knee_lateral", "knee_medial"});
  } else {
    used.push_back("knee");
  }
  // The ankle centre: the tibia's distal end, and the third point of the hip-knee-ankle
  // plane that gives the femur's z without condyles.
  if (joint == Joint::knee || !condyles) {
    if (malleoli) {
      used.insert(used.end(), {"ankle_lateral", "ankle_medial"});
    } else {
      used.push_back("ankle");
    }
  }
  if (joint == Joint::hip) used.insert(used.end(), {"other_hip", "shoulder", "other_shoulder"});
  if (joint == Joint::knee && !malleoli) used.push_back("toe");  // tibia z from the knee-ankle-toe plane
  return used;
}

namespace {

bool has_all(const kinelab::Points3D& points, const RoleColumns& columns, Eigen::Index f) {
  for (const auto& [role, column] : columns)
    if (!points.has(f, column)) return false;
  return true;
}

}  // namespace

std::optional<JointFrames> joint_frames(const kinelab::Points3D& points, const RoleColumns& columns, Joint joint,
                                        Side side, Eigen::Index f, double parallel_threshold_rad) {
  if (!has_all(points, columns, f)) return std::nullopt;
  auto p = [&](const char* role) -> Eigen::Vector3d { return points.at(f, columns.at(role)); };
  const bool condyles = columns.count("knee_lateral") != 0;
  const bool malleoli = columns.count("ankle_lateral") != 0;
  const double right = side == Side::right ? 1.0 : -1.0;  // lateral points right on the right side

  const Eigen::Vector3d hip = p("hip");
  const Eigen::Vector3d knee = condyles ? Eigen::Vector3d(0.5 * (p("knee_lateral") + p("knee_medial"))) : p("knee");
  const bool needs_ankle = joint == Joint::knee || !condyles;
  const Eigen::Vector3d ankle = !needs_ankle ? Eigen::Vector3d::Zero()
                                : malleoli   ? Eigen::Vector3d(0.5 * (p("ankle_lateral") + p("ankle_medial")))
                                             : p("ankle");
  auto femur = [&]() {
    // ISB femur: y from the knee centre to the hip centre; z to the right, from the condyles
    // (lateral - medial on the right side) or else the normal of the hip-knee-ankle plane,
    // (hip - knee) x (ankle - knee), which points right while the knee flexes forward.
    const Eigen::Vector3d z_ref = condyles ? Eigen::Vector3d(right * (p("knee_lateral") - p("knee_medial")))
                                           : Eigen::Vector3d((hip - knee).cross(ankle - knee));
    return km::frame_from_y_and_z_reference(hip - knee, z_ref, hip, parallel_threshold_rad);
  };
  JointFrames frames;
  if (joint == Joint::hip) {
    // Pelvis from the hip joint centres and the trunk: z from the left to the right hip,
    // y the part of (mid-shoulders - mid-hips) perpendicular to it, x = y x z (anterior).
    const Eigen::Vector3d to_right = right * (hip - p("other_hip"));
    const Eigen::Vector3d mid_hips = 0.5 * (hip + p("other_hip"));
    const Eigen::Vector3d up = 0.5 * (p("shoulder") + p("other_shoulder")) - mid_hips;
    // frame_from_y_and_z_reference keeps y exact and checks the two are not parallel; the
    // pelvis keeps z (the hip line) exact instead: x = up x z, y = z x x.
    km::SegmentFrameResult pelvis = km::frame_from_y_and_z_reference(up, to_right, mid_hips, parallel_threshold_rad);
    if (pelvis.status == km::FrameStatus::ok) {
      const Eigen::Vector3d z = to_right.normalized();
      const Eigen::Vector3d x = up.cross(z).normalized();
      pelvis.frame.axes.col(0) = x;
      pelvis.frame.axes.col(1) = z.cross(x);
      pelvis.frame.axes.col(2) = z;
    }
    frames.proximal = pelvis;
    frames.distal = femur();
  } else {
    // Tibia: y from the ankle centre to the knee centre; z to the right, from the malleoli
    // or else the normal of the knee-ankle-toe plane, (toe - ankle) x (knee - ankle).
    const Eigen::Vector3d z_ref = malleoli ? Eigen::Vector3d(right * (p("ankle_lateral") - p("ankle_medial")))
                                           : Eigen::Vector3d((p("toe") - ankle).cross(knee - ankle));
    frames.proximal = femur();
    frames.distal = km::frame_from_y_and_z_reference(knee - ankle, z_ref, ankle, parallel_threshold_rad);
  }
  return frames;
}

}  // namespace kinelab_joint_angles
