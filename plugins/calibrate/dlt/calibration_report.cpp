#include "calibration_report.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <ostream>

#include <kinelab/error.hpp>
#include <kinelab/io/csv_writer.hpp>
#include <kinelab/math/dlt.hpp>

namespace kinelab_calibrate_dlt {
namespace {

using kinelab::DataError;
namespace dlt = kinelab::dlt;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Calibrates camera `cam` from the control points it shows, leaving out point `exclude`.
dlt::DltFit calibrate_camera(const ControlPoints& control, const CameraInput& cam, int parameters,
                             std::optional<Eigen::Index> exclude, std::vector<Eigen::Index>* used_out) {
  std::vector<Eigen::Index> used;
  for (Eigen::Index i = 0; i < cam.image.uv_px.cols(); ++i)
    if (!std::isnan(cam.image.uv_px(0, i)) && i != exclude) used.push_back(i);
  Eigen::Matrix3Xd object(3, static_cast<Eigen::Index>(used.size()));
  Eigen::Matrix2Xd image(2, static_cast<Eigen::Index>(used.size()));
  dlt::DltOptions options;
  options.parameters = parameters;
  options.camera = cam.name;
  for (std::size_t k = 0; k < used.size(); ++k) {
    object.col(static_cast<Eigen::Index>(k)) = control.xyz_m.col(used[k]);
    image.col(static_cast<Eigen::Index>(k)) = cam.image.uv_px.col(used[k]);
    options.point_names.push_back(control.names[static_cast<std::size_t>(used[k])]);
  }
  if (used_out) *used_out = used;
  return dlt::calibrate_dlt(object, image, options);
}

/// Position of control point `p` from the cameras that show it, or NaN with fewer than 2.
Eigen::Vector3d reconstruct(const std::vector<kinelab::CameraCalibration>& cams, const std::vector<CameraInput>& inputs,
                            Eigen::Index p) {
  std::vector<dlt::TriangulationCamera> tc;
  std::vector<double> uv;
  for (std::size_t c = 0; c < cams.size(); ++c) {
    tc.push_back(dlt::make_triangulation_camera(cams[c]));
    uv.push_back(inputs[c].image.uv_px(0, p));
    uv.push_back(inputs[c].image.uv_px(1, p));
  }
  return dlt::triangulate_point(tc, uv, {}).xyz;
}

}  // namespace

CalibrationOutcome calibrate_and_report(const ControlPoints& control, const std::vector<CameraInput>& cameras,
                                        int parameters) {
  CalibrationOutcome out;
  const auto n_points = static_cast<Eigen::Index>(control.names.size());
  std::vector<std::vector<Eigen::Index>> used(cameras.size());
  std::vector<Eigen::VectorXd> residuals(cameras.size());
  // Coplanar control points are the control-point file's fault, whatever a view shows: say
  // so against that file (a view that shows only a coplanar part is its image points' fault).
  if (n_points >= (parameters == 16 ? 8 : 6)) {
    dlt::DltOptions options;
    options.parameters = parameters;
    try {
      dlt::check_not_coplanar(control.xyz_m, options);
    } catch (const DataError& e) {
      throw DataError(control.source + ": " + e.what());
    }
  }
  for (std::size_t c = 0; c < cameras.size(); ++c) {
    try {
      dlt::DltFit fit = calibrate_camera(control, cameras[c], parameters, std::nullopt, &used[c]);
      if (!fit.converged)
        out.notes.push_back("camera '" + cameras[c].name + "': the 16-parameter iteration stopped after " +
                            std::to_string(fit.iterations) + " iterations without converging");
      residuals[c] = fit.residual_px;
      out.set.cameras.push_back(fit.camera);
    } catch (const DataError& e) {
      throw DataError(cameras[c].image.source + ": " + e.what());
    }
  }

  std::vector<std::string> too_few_views, no_loo;
  std::string first_loo_reason;
  for (Eigen::Index p = 0; p < n_points; ++p) {
    const std::string& name = control.names[static_cast<std::size_t>(p)];
    int seen_by = 0;
    for (std::size_t c = 0; c < cameras.size(); ++c) {
      for (std::size_t k = 0; k < used[c].size(); ++k) {
        if (used[c][k] != p) continue;
        kinelab::ControlPointResidual row;
        row.point = name;
        row.camera = cameras[c].name;
        row.residual_px = residuals[c][static_cast<Eigen::Index>(k)];
        out.set.residuals.push_back(row);
        ++seen_by;
      }
    }
    kinelab::ControlPointResidual row;
    row.point = name;
    if (seen_by < 2) {
      too_few_views.push_back(name);
      out.set.residuals.push_back(row);
      continue;
    }
    const Eigen::Vector3d truth = control.xyz_m.col(p);
    row.error_mm = 1000.0 * (reconstruct(out.set.cameras, cameras, p) - truth).norm();

    // Leave-one-out: recalibrate every camera that shows the point without it, reconstruct it.
    std::vector<kinelab::CameraCalibration> loo = out.set.cameras;
    std::string why_not;
    for (std::size_t c = 0; c < cameras.size() && why_not.empty(); ++c) {
      if (std::isnan(cameras[c].image.uv_px(0, p))) continue;
      try {
        loo[c] = calibrate_camera(control, cameras[c], parameters, p, nullptr).camera;
      } catch (const DataError& e) {
        why_not = e.what();
      }
    }
    if (why_not.empty()) {
      row.loo_error_mm = 1000.0 * (reconstruct(loo, cameras, p) - truth).norm();
    } else {
      if (no_loo.empty()) first_loo_reason = why_not;
      no_loo.push_back(name);
    }
    out.set.residuals.push_back(row);
  }
  auto list = [](const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "'" : ", '") + n + "'";
    return s;
  };
  if (!too_few_views.empty())
    out.notes.push_back(std::to_string(too_few_views.size()) +
                        " control point(s) shown by fewer than 2 cameras have "
                        "no object-space errors: " +
                        list(too_few_views));
  if (!no_loo.empty())
    out.notes.push_back(std::to_string(no_loo.size()) + " control point(s) have no leave-one-out error (" +
                        list(no_loo) + "), because a camera cannot be calibrated without them, e.g. without '" +
                        no_loo.front() + "': " + first_loo_reason);
  return out;
}

void write_residuals_csv(std::ostream& os, const kinelab::CameraSet& set) {
  kinelab::io::CsvWriter w(os);
  w.header({"point", "camera", "residual_px", "error_mm", "loo_error_mm"});
  for (const auto& r : set.residuals) {
    w.cell(std::string_view(r.point));
    w.cell(std::string_view(r.camera));
    w.cell(r.residual_px);
    w.cell(r.error_mm);
    w.cell(r.loo_error_mm);
    w.end_row();
  }
  w.finish();
}

}  // namespace kinelab_calibrate_dlt
