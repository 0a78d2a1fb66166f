// Segment frames: the paper's eqs 9–11 and a y-primary/z-secondary frame for the JCS.
#include "kinelab/math/segment_frame.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace kinelab::math {
namespace {

double sin_floor(double parallel_threshold_rad) {
  return std::sin(std::max(parallel_threshold_rad, kMinParallelThresholdRad));
}

}  // namespace

SegmentFrameResult paper_segment_frame(const Eigen::Vector3d& proximal_m, const Eigen::Vector3d& distal_m,
                                       const Eigen::Vector3d& adjacent_proximal_m,
                                       const Eigen::Vector3d& adjacent_distal_m, double mass_centre_ratio,
                                       double parallel_threshold_rad) {
  SegmentFrameResult out;
  const Eigen::Vector3d y_i = proximal_m - distal_m;                       // distal → proximal
  const Eigen::Vector3d y_prev = adjacent_proximal_m - adjacent_distal_m;  // same rule, segment i−1
  const double len_i = y_i.norm();
  const double len_prev = y_prev.norm();
  if (!(len_i >= kMinSegmentLengthM) || !(len_prev >= kMinSegmentLengthM)) {
    out.status = FrameStatus::zero_length;
    return out;
  }
  const Eigen::Vector3d dz = y_i.cross(y_prev);  // eq. 9
  out.sin_angle = dz.norm() / (len_i * len_prev);
  if (!(out.sin_angle > sin_floor(parallel_threshold_rad))) {
    out.status = FrameStatus::parallel;
    return out;
  }
  const Eigen::Vector3d dx = y_i.cross(dz);  // eq. 10
  out.frame.axes.col(0) = dx.normalized();   // eq. 11
  out.frame.axes.col(1) = y_i / len_i;
  out.frame.axes.col(2) = dz.normalized();
  out.frame.origin_m = proximal_m + mass_centre_ratio * (distal_m - proximal_m);
  out.status = FrameStatus::ok;
  return out;
}

SegmentFrameResult frame_from_y_and_z_reference(const Eigen::Vector3d& long_axis, const Eigen::Vector3d& z_reference,
                                                const Eigen::Vector3d& origin_m, double parallel_threshold_rad) {
  SegmentFrameResult out;
  const double len_y = long_axis.norm();
  const double len_z = z_reference.norm();
  if (!(len_y >= kMinSegmentLengthM) || !(len_z >= kMinSegmentLengthM)) {
    out.status = FrameStatus::zero_length;
    return out;
  }
  const Eigen::Vector3d e_y = long_axis / len_y;
  // x = y × z_ref is perpendicular to both; then z = x × y is z_ref's part perpendicular to y.
  const Eigen::Vector3d dx = e_y.cross(z_reference);
  out.sin_angle = dx.norm() / len_z;
  if (!(out.sin_angle > sin_floor(parallel_threshold_rad))) {
    out.status = FrameStatus::parallel;
    return out;
  }
  const Eigen::Vector3d e_x = dx.normalized();
  out.frame.axes.col(0) = e_x;
  out.frame.axes.col(1) = e_y;
  out.frame.axes.col(2) = e_x.cross(e_y);
  out.frame.origin_m = origin_m;
  out.status = FrameStatus::ok;
  return out;
}

}  // namespace kinelab::math
