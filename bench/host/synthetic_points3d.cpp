#include "synthetic_points3d.hpp"

#include <cmath>
#include <numbers>
#include <string>

namespace kinelab::bench {

Points3D make_synthetic_points3d(Eigen::Index frames, Eigen::Index landmarks, double fps) {
  Points3D p;
  for (Eigen::Index l = 0; l < landmarks; ++l) p.landmarks.push_back("marker_" + std::to_string(l));
  p.fps = fps;
  p.t0_s = 0.0;
  p.first_frame = 0;
  p.xyz_m.resize(frames, 3 * landmarks);
  p.residual_px.setConstant(frames, landmarks, 0.5);
  p.cameras_used.setConstant(frames, landmarks, 2);
  const double omega_rad_s = 2.0 * std::numbers::pi * 1.5;
  for (Eigen::Index f = 0; f < frames; ++f) {
    const double t_s = p.time_s(f);
    for (Eigen::Index l = 0; l < landmarks; ++l) {
      const double amplitude_m = 0.1 * (1.0 + static_cast<double>(l) / static_cast<double>(landmarks));
      auto x = p.at(f, l);
      x << 8.0 * t_s, 1.0 + amplitude_m * std::sin(omega_rad_s * t_s), 0.02 * static_cast<double>(l);
    }
  }
  return p;
}

}  // namespace kinelab::bench
