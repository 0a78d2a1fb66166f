#include "kinelab/math/sample_runs.hpp"

#include <cmath>

namespace kinelab::math {

std::vector<SampleRun> finite_runs(const ConstSampleView& x) {
  std::vector<SampleRun> runs;
  const Eigen::Index n = x.size();
  Eigen::Index i = 0;
  while (i < n) {
    while (i < n && !std::isfinite(x[i])) ++i;
    const Eigen::Index begin = i;
    while (i < n && std::isfinite(x[i])) ++i;
    if (i > begin) runs.push_back({begin, i - begin});
  }
  return runs;
}

}  // namespace kinelab::math
