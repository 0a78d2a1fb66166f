// Intrinsic Euler/Cardan sequences; for the paper's XYX these are eqs 4–8 and 15–17.
#include "kinelab/math/euler.hpp"

#include <cctype>
#include <cmath>
#include <numbers>
#include <string>

#include "kinelab/error.hpp"

namespace kinelab::math {
namespace {

constexpr double kPi = std::numbers::pi;

struct SequenceIndices {
  int i = 0;       // first (and, for proper sequences, third) axis
  int j = 0;       // middle axis
  int k = 0;       // the third distinct axis: the last axis of a Cardan sequence
  double s = 1.0;  // +1 when (i, j, k) is a cyclic (even) permutation of (0, 1, 2), else −1
  bool proper = false;
};

SequenceIndices indices(EulerSequence sequence) {
  const auto axes = sequence_axes(sequence);
  SequenceIndices n;
  n.i = axis_index(axes[0]);
  n.j = axis_index(axes[1]);
  n.proper = axes[0] == axes[2];
  n.k = 3 - n.i - n.j;
  n.s = (n.j - n.i + 3) % 3 == 1 ? 1.0 : -1.0;
  return n;
}

}  // namespace

const std::array<EulerSequence, 12>& all_euler_sequences() {
  static const std::array<EulerSequence, 12> all{
      EulerSequence::XYX, EulerSequence::XYZ, EulerSequence::XZX, EulerSequence::XZY,
      EulerSequence::YXY, EulerSequence::YXZ, EulerSequence::YZX, EulerSequence::YZY,
      EulerSequence::ZXY, EulerSequence::ZXZ, EulerSequence::ZYX, EulerSequence::ZYZ};
  return all;
}

std::string_view to_string(EulerSequence sequence) {
  switch (sequence) {
    case EulerSequence::XYX: return "XYX";
    case EulerSequence::XYZ: return "XYZ";
    case EulerSequence::XZX: return "XZX";
    case EulerSequence::XZY: return "XZY";
    case EulerSequence::YXY: return "YXY";
    case EulerSequence::YXZ: return "YXZ";
    case EulerSequence::YZX: return "YZX";
    case EulerSequence::YZY: return "YZY";
    case EulerSequence::ZXY: return "ZXY";
    case EulerSequence::ZXZ: return "ZXZ";
    case EulerSequence::ZYX: return "ZYX";
    case EulerSequence::ZYZ: return "ZYZ";
    case EulerSequence::invalid: break;
  }
  return "invalid";
}

std::optional<EulerSequence> parse_euler_sequence(std::string_view text) {
  std::string upper(text);
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (EulerSequence s : all_euler_sequences())
    if (to_string(s) == upper) return s;
  return std::nullopt;
}

std::array<Axis, 3> sequence_axes(EulerSequence sequence) {
  constexpr Axis X = Axis::x, Y = Axis::y, Z = Axis::z;
  switch (sequence) {
    case EulerSequence::XYX: return {X, Y, X};
    case EulerSequence::XYZ: return {X, Y, Z};
    case EulerSequence::XZX: return {X, Z, X};
    case EulerSequence::XZY: return {X, Z, Y};
    case EulerSequence::YXY: return {Y, X, Y};
    case EulerSequence::YXZ: return {Y, X, Z};
    case EulerSequence::YZX: return {Y, Z, X};
    case EulerSequence::YZY: return {Y, Z, Y};
    case EulerSequence::ZXY: return {Z, X, Y};
    case EulerSequence::ZXZ: return {Z, X, Z};
    case EulerSequence::ZYX: return {Z, Y, X};
    case EulerSequence::ZYZ: return {Z, Y, Z};
    case EulerSequence::invalid: break;
  }
  throw Error("sequence_axes: invalid Euler sequence");
}

bool is_proper_euler(EulerSequence sequence) {
  const auto axes = sequence_axes(sequence);
  return axes[0] == axes[2];
}

Eigen::Matrix3d euler_to_matrix(EulerSequence sequence, const Eigen::Vector3d& angles_rad) {
  const auto axes = sequence_axes(sequence);
  // Intrinsic: each turn is about the already-turned axis, so the matrices multiply on the
  // right. For XYX this is Rx(Θ) Ry(Ψ) Rx(Φ) = ([Φ][Ψ][Θ])ᵀ, eqs 4 and 8.
  return rotation_about(axes[0], angles_rad[0]) * rotation_about(axes[1], angles_rad[1]) *
         rotation_about(axes[2], angles_rad[2]);
}

EulerAngles matrix_to_euler(EulerSequence sequence, const Eigen::Matrix3d& r, double gimbal_threshold_rad) {
  const SequenceIndices n = indices(sequence);
  const int i = n.i, j = n.j, k = n.k;
  const double s = n.s;
  EulerAngles out;
  double a = 0.0, b = 0.0, c = 0.0;
  if (n.proper) {
    // R = R_i(a) R_j(b) R_i(c): R(i,i) = cos b, R(i,j) = sin b sin c, R(i,k) = s sin b cos c,
    // R(j,i) = sin a sin b, R(k,i) = −s cos a sin b. For XYX (i, j, k) = (x, y, z), s = +1
    // and column i is e_x = (x1, x2, x3): b = Ψ (eq. 16), a = Θ (eq. 17), c = Φ (eq. 15,
    // with z1 = x2 y3 − x3 y2 = R(x,z)).
    // Entries are at most 1 in size: sqrt(x² + y²) cannot overflow (hypot is slower).
    b = std::atan2(std::sqrt(r(i, j) * r(i, j) + r(i, k) * r(i, k)), r(i, i));
    out.singularity_distance_rad = std::min(b, kPi - b);
  } else {
    // R = R_i(a) R_j(b) R_k(c): R(i,k) = s sin b, R(j,k) = −s sin a cos b, R(k,k) = cos a cos b,
    // R(i,j) = −s cos b sin c, R(i,i) = cos b cos c.
    b = std::atan2(s * r(i, k), std::sqrt(r(i, i) * r(i, i) + r(i, j) * r(i, j)));
    out.singularity_distance_rad = kPi / 2 - std::abs(b);
  }
  out.gimbal_lock = out.singularity_distance_rad <= gimbal_threshold_rad;
  if (out.gimbal_lock) {
    // Only a ± c is determined. With c = 0, column j of R is R_i(a) R_j(b) e_j = R_i(a) e_j
    // = cos a e_j + s sin a e_k whatever b is, which gives a.
    c = 0.0;
    a = std::atan2(s * r(k, j), r(j, j));
  } else if (n.proper) {
    a = std::atan2(r(j, i), -s * r(k, i));
    c = std::atan2(r(i, j), s * r(i, k));
  } else {
    a = std::atan2(-s * r(j, k), r(k, k));
    c = std::atan2(-s * r(i, j), r(i, i));
  }
  // atan2 returns [−π, π]; −π and π are the same angle, report π as the range says (−π, π].
  out.angles_rad = Eigen::Vector3d(a <= -kPi ? kPi : a, b, c <= -kPi ? kPi : c);
  return out;
}

Eigen::Vector3d equivalent_euler(EulerSequence sequence, const Eigen::Vector3d& angles_rad) {
  const double b = is_proper_euler(sequence) ? -angles_rad[1] : kPi - angles_rad[1];
  return Eigen::Vector3d(angles_rad[0] + kPi, b, angles_rad[2] + kPi);
}

Eigen::Vector3d canonical_euler(EulerSequence sequence, const Eigen::Vector3d& angles_rad) {
  Eigen::Vector3d q(angles_rad[0], wrap_to_pi(angles_rad[1]), angles_rad[2]);
  const bool proper = is_proper_euler(sequence);
  const bool outside = proper ? q[1] < 0.0 : std::abs(q[1]) > kPi / 2;
  if (outside) {
    q = equivalent_euler(sequence, q);
    // For Cardan sequences π − b of a b below −π/2 lands above 3π/2: wrap again.
    q[1] = wrap_to_pi(q[1]);
  }
  return Eigen::Vector3d(wrap_to_pi(q[0]), q[1], wrap_to_pi(q[2]));
}

double wrap_to_pi(double angle_rad) {
  if (!std::isfinite(angle_rad)) return angle_rad;
  double w = std::remainder(angle_rad, 2.0 * kPi);  // [−π, π]
  if (w <= -kPi) w += 2.0 * kPi;
  return w;
}

}  // namespace kinelab::math
