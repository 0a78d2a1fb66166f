#include "gap_filling.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <thread>
#include <vector>

#include <kinelab/math/cubic_spline.hpp>

namespace kinelab_fill {
namespace {

bool valid(const kinelab::Points3D& p, Eigen::Index f, Eigen::Index l) {
  const double* x = p.xyz_m.data() + f * p.xyz_m.cols() + 3 * l;
  return !std::isnan(x[0]) && !std::isnan(x[1]) && !std::isnan(x[2]);
}

struct Counts {
  std::int64_t filled = 0, gaps_filled = 0, gaps_left = 0;
};

void fill_landmark(const kinelab::Points3D& in, Eigen::Index l, std::int64_t max_gap, kinelab::Points3D& out,
                   Counts& counts) {
  const auto runs = kinelab::math::valid_runs(in.frames(), [&](Eigen::Index f) { return valid(in, f, l); });
  for (std::size_t i = 1; i < runs.size(); ++i) {
    const Eigen::Index gap = runs[i].begin - (runs[i - 1].begin + runs[i - 1].length);
    if (gap > max_gap) ++counts.gaps_left;
    else ++counts.gaps_filled;
  }
  const auto segments = kinelab::math::bridge_gaps(runs, static_cast<Eigen::Index>(max_gap));
  kinelab::math::NaturalCubicSpline spline;
  std::vector<double> t, y, x, values;
  for (const auto& seg : segments) {
    t.clear();
    x.clear();
    for (Eigen::Index f = seg.begin; f < seg.begin + seg.length; ++f)
      (valid(in, f, l) ? t : x).push_back(static_cast<double>(f));
    if (x.empty()) continue;  // a single run: nothing to fill
    values.resize(x.size());
    for (Eigen::Index axis = 0; axis < 3; ++axis) {
      y.clear();
      for (double f : t) y.push_back(in.xyz_m(static_cast<Eigen::Index>(f), 3 * l + axis));
      spline.fit(t, y);
      spline.evaluate_sorted(x, values);
      for (std::size_t k = 0; k < x.size(); ++k) out.xyz_m(static_cast<Eigen::Index>(x[k]), 3 * l + axis) = values[k];
    }
    for (double f : x) {
      const auto row = static_cast<Eigen::Index>(f);
      if (out.residual_px.size()) out.residual_px(row, l) = std::numeric_limits<double>::quiet_NaN();
      if (out.cameras_used.size()) out.cameras_used(row, l) = 0;
    }
    counts.filled += static_cast<std::int64_t>(x.size());
  }
}

}  // namespace

kinelab::Points3D fill_gaps(const kinelab::Points3D& points, std::int64_t max_gap, unsigned threads, FillReport& report) {
  kinelab::Points3D out = points;  // a new object; the input stays untouched
  const Eigen::Index n = points.landmark_count();
  if (out.residual_px.rows() != out.frames() || out.residual_px.cols() != n)
    out.residual_px.setConstant(out.frames(), n, std::numeric_limits<double>::quiet_NaN());
  if (out.cameras_used.rows() != out.frames() || out.cameras_used.cols() != n) out.cameras_used.setZero(out.frames(), n);

  const unsigned workers = static_cast<unsigned>(std::clamp<Eigen::Index>(threads, 1, std::max<Eigen::Index>(n, 1)));
  std::vector<Counts> counts(workers);
  std::vector<std::exception_ptr> errors(workers);
  std::atomic<Eigen::Index> next{0};
  auto work = [&](unsigned w) {
    try {
      for (Eigen::Index l; (l = next.fetch_add(1)) < n;) fill_landmark(points, l, max_gap, out, counts[w]);
    } catch (...) {
      errors[w] = std::current_exception();
      next.store(n);
    }
  };
  if (workers == 1) {
    work(0);
  } else {
    std::vector<std::thread> pool;
    for (unsigned w = 0; w < workers; ++w) pool.emplace_back(work, w);
    for (auto& th : pool) th.join();
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  report = {};
  for (const auto& c : counts) {
    report.filled += c.filled;
    report.gaps_filled += c.gaps_filled;
    report.gaps_left += c.gaps_left;
  }
  return out;
}

}  // namespace kinelab_fill
