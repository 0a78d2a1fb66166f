#include "kinelab/render/follow.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "kinelab/number_text.hpp"
#include "kinelab/suggest.hpp"

namespace kinelab::render {

LandmarkFollow::LandmarkFollow(const Points3D& points, std::string_view landmark, double width)
    : width_m(width) {
  if (!(std::isfinite(width) && width > 0.0))
    throw std::invalid_argument("LandmarkFollow: width_m = " + number_text(width) +
                                " must be positive and finite");
  const std::optional<Eigen::Index> l = points.landmark_index(landmark);
  if (!l)
    throw std::invalid_argument("LandmarkFollow: no landmark '" + std::string(landmark) + "'" +
                                did_you_mean(std::string(landmark), points.landmarks));

  // Present: all three coordinates finite (kinelab marks a missing point NaN in X, Y and Z).
  const auto present = [&points, l](Eigen::Index f) { return points.at(f, *l).allFinite(); };
  const Eigen::Index n = points.frames();
  Eigen::Index first = 0;
  while (first < n && !present(first)) ++first;
  if (first == n)
    throw std::invalid_argument("LandmarkFollow: landmark '" + std::string(landmark) + "' is missing in all " +
                                std::to_string(n) + " frames; there is nothing to follow");

  centres_m.reserve(static_cast<std::size_t>(n));
  held.reserve(static_cast<std::size_t>(n));
  Eigen::Vector3d last = points.at(first, *l);  // before the first sighting: the first one
  for (Eigen::Index f = 0; f < n; ++f) {
    const bool seen = present(f);
    if (seen) last = points.at(f, *l);
    centres_m.push_back(last);
    held.push_back(!seen);
  }
}

Zoom LandmarkFollow::zoom(Eigen::Index f) const {
  if (f < 0 || f >= frames())
    throw std::out_of_range("LandmarkFollow: frame " + std::to_string(f) + " is outside 0.." +
                            std::to_string(frames() - 1));
  return Zoom{centres_m[static_cast<std::size_t>(f)], width_m};
}

}  // namespace kinelab::render
