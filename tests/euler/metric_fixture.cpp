#include "metric_fixture.hpp"

#include <stdexcept>

namespace kinelab::test {

Value pair(const std::string& from, const std::string& to) { return Value(Value::List{Value(from), Value(to)}); }

std::shared_ptr<Points3D> make_points(const std::vector<std::string>& landmarks, Eigen::Index frames, double fps) {
  auto p = std::make_shared<Points3D>();
  p->landmarks = landmarks;
  p->fps = fps;
  p->resize_missing(frames);
  return p;
}

void set_point(Points3D& points, const std::string& name, Eigen::Index f, const Eigen::Vector3d& xyz_m) {
  const auto l = points.landmark_index(name);
  if (!l) throw std::runtime_error("no landmark '" + name + "'");
  points.at(f, *l) = xyz_m;
}

}  // namespace kinelab::test
