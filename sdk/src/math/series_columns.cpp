// Building a SeriesSet column by column.
#include "kinelab/math/series_columns.hpp"

#include <string>

#include "kinelab/error.hpp"

namespace kinelab::math {

SeriesSet series_on_time_base(const Points3D& points) {
  SeriesSet set;
  set.fps = points.fps;
  set.t0_s = points.t0_s;
  set.first_frame = points.first_frame;
  set.values.resize(points.frames(), 0);
  return set;
}

void append_series(SeriesSet& set, SeriesInfo info, const Eigen::VectorXd& values) {
  if (values.size() != set.values.rows())
    throw Error("append_series: series '" + info.name + "' has " + std::to_string(values.size()) +
                " samples, the set has " + std::to_string(set.values.rows()) + " frames");
  set.values.conservativeResize(Eigen::NoChange, set.values.cols() + 1);
  set.values.col(set.values.cols() - 1) = values;
  set.series.push_back(std::move(info));
}

}  // namespace kinelab::math
