#pragma once
// Inputs for the metric plugin tests of tests/euler: Points3D built frame by frame and
// landmark-pair params. The plugins run through the testing kit (kinelab/testing.hpp);
// support/stock_plugin.hpp loads them from the build.
#include <memory>
#include <string>
#include <vector>

#include <kinelab/kinelab.hpp>

#include "support/stock_plugin.hpp"

namespace kinelab::test {

/// A Value list of strings: landmark pair [from, to].
Value pair(const std::string& from, const std::string& to);

/// Points3D with `landmarks`, `frames` rows at `fps`, all missing; fill with set_point().
std::shared_ptr<Points3D> make_points(const std::vector<std::string>& landmarks, Eigen::Index frames, double fps);
/// Sets landmark `name` in frame `f`.
void set_point(Points3D& points, const std::string& name, Eigen::Index f, const Eigen::Vector3d& xyz_m);

}  // namespace kinelab::test
