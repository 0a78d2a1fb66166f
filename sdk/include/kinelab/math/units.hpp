#pragma once
/// \file
/// Angle unit conversion: series are reported in degrees, the math works in radians.

#include <numbers>

namespace kinelab {

/// Degrees per radian: `angle_deg = angle_rad * kRadToDeg`.
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;
/// Radians per degree: `angle_rad = angle_deg * kDegToRad`.
inline constexpr double kDegToRad = std::numbers::pi / 180.0;

}  // namespace kinelab
