#include "synthetic_cameras.hpp"

#include <algorithm>

#include <Eigen/Geometry>

namespace kinelab::test {

CameraCalibration SyntheticCamera::calibration(const std::string& name, bool with_lens) const {
  CameraCalibration c;
  c.name = name;
  c.dlt = dlt;
  if (with_lens) {
    c.lens = lens;
    c.parameters = 16;
  }
  return c;
}

Eigen::Vector2d SyntheticCamera::observe(const Eigen::Vector3d& x, bool with_lens) const {
  const Eigen::Vector3d xc = r * x + t;
  double xn = xc.x() / xc.z(), yn = xc.y() / xc.z();
  if (with_lens) {
    // OpenCV's model, written out: k1, k2, k3 radial, p1, p2 tangential.
    const double k1 = lens[0], k2 = lens[1], k3 = lens[2], p1 = lens[3], p2 = lens[4];
    const double r2 = xn * xn + yn * yn;
    const double radial = 1 + k1 * r2 + k2 * r2 * r2 + k3 * r2 * r2 * r2;
    const double xd = xn * radial + 2 * p1 * xn * yn + p2 * (r2 + 2 * xn * xn);
    const double yd = yn * radial + p1 * (r2 + 2 * yn * yn) + 2 * p2 * xn * yn;
    xn = xd;
    yn = yd;
  }
  return {k(0, 0) * xn + k(0, 1) * yn + k(0, 2), k(1, 1) * yn + k(1, 2)};
}

SyntheticCamera make_camera(const Eigen::Vector3d& position, const Eigen::Vector3d& target, double f_px, double cx_px,
                            double cy_px) {
  SyntheticCamera c;
  c.k << f_px, 0, cx_px, 0, f_px, cy_px, 0, 0, 1;
  const Eigen::Vector3d z = (target - position).normalized();                // optical axis
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitY()).normalized();  // image right
  const Eigen::Vector3d y = z.cross(x);                                      // image down
  c.r.row(0) = x.transpose();
  c.r.row(1) = y.transpose();
  c.r.row(2) = z.transpose();
  c.t = -c.r * position;
  c.p.leftCols<3>() = c.k * c.r;
  c.p.col(3) = c.k * c.t;
  const Eigen::Matrix<double, 3, 4> q = c.p / c.p(2, 3);
  c.dlt << q(0, 0), q(0, 1), q(0, 2), q(0, 3), q(1, 0), q(1, 1), q(1, 2), q(1, 3), q(2, 0), q(2, 1), q(2, 2);
  return c;
}

std::vector<SyntheticCamera> four_cameras() {
  const Eigen::Vector3d centre(0.0, 1.0, 0.0);
  return {make_camera({7.0, 1.6, 0.5}, centre, 1400.0), make_camera({0.8, 1.2, 6.5}, centre, 1500.0, 955.0, 545.0),
          make_camera({-5.5, 2.2, 4.0}, centre, 1300.0, 962.0, 538.0), make_camera({-0.5, 2.5, -8.5}, centre, 1800.0)};
}

Eigen::Matrix3Xd random_points(int n, std::uint32_t seed, const Eigen::Vector3d& centre, const Eigen::Vector3d& half) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix3Xd x(3, n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) x(k, i) = centre[k] + half[k] * u(rng);
  return x;
}

Eigen::Matrix2Xd project_all(const SyntheticCamera& camera, const Eigen::Matrix3Xd& x, bool with_lens, double sigma_px,
                             std::mt19937* rng) {
  std::normal_distribution<double> noise(0.0, 1.0);
  Eigen::Matrix2Xd uv(2, x.cols());
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    uv.col(i) = camera.observe(x.col(i), with_lens);
    if (sigma_px > 0.0) {
      uv(0, i) += sigma_px * noise(*rng);
      uv(1, i) += sigma_px * noise(*rng);
    }
  }
  return uv;
}

double coefficient_relative_error(const dlt::Coefficients& a, const dlt::Coefficients& b) {
  const int groups[5][2] = {{0, 3}, {3, 4}, {4, 7}, {7, 8}, {8, 11}};
  double worst = 0.0;
  for (const auto& g : groups) {
    const double scale = b.segment(g[0], g[1] - g[0]).norm();
    worst = std::max(worst, (a - b).segment(g[0], g[1] - g[0]).cwiseAbs().maxCoeff() / scale);
  }
  return worst;
}

}  // namespace kinelab::test
