// calibrate.dlt: DLT calibration of every camera from control points (the paper's step 2;
// the DLT of Abdel-Aziz & Karara 1971 solved for L1..L11 per camera), with a residual report and the calibration files.
#include <cmath>
#include <memory>
#include <sstream>

#include <kinelab/io/calibration_file.hpp>
#include <kinelab/io/line_end_check.hpp>
#include <kinelab/kinelab.hpp>

#include "calibration_points_csv.hpp"
#include "calibration_report.hpp"

namespace {

namespace cal = kinelab_calibrate_dlt;

std::string fixed(double v, int digits) {
  if (std::isnan(v)) return "n/a";
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

class CalibrateDltStage final : public kinelab::Stage {
 public:
  CalibrateDltStage(std::filesystem::path control, std::vector<std::pair<std::string, std::filesystem::path>> images,
                    int parameters, double units_per_metre)
      : control_(std::move(control)),
        images_(std::move(images)),
        parameters_(parameters),
        units_per_metre_(units_per_metre) {}

  kinelab::Outputs run(const kinelab::Inputs&, kinelab::StageContext& ctx) override {
    const cal::ControlPoints control = cal::read_control_points(control_, units_per_metre_);
    // A cut last row (no line end) is read as it stands, with the warning the point readers give.
    if (auto cut = kinelab::io::unterminated_last_line(control_, control.last_row)) ctx.log().warn(*cut);
    std::vector<cal::CameraInput> cameras;
    for (const auto& [name, file] : images_) {
      cameras.push_back({name, cal::read_image_points(file, control)});
      const auto& ip = cameras.back().image;
      if (!ip.last_row.empty())
        if (auto cut = kinelab::io::unterminated_last_line(file, ip.last_row)) ctx.log().warn(*cut);
      if (ip.digitised < static_cast<int>(control.names.size()))
        ctx.log().info("camera '" + name + "': " + std::to_string(ip.digitised) + " of " +
                       std::to_string(control.names.size()) +
                       " control points digitised; the others are skipped "
                       "for this view");
    }

    cal::CalibrationOutcome outcome = cal::calibrate_and_report(control, cameras, parameters_);
    for (const auto& c : outcome.set.cameras)
      ctx.log().info("camera '" + c.name + "': " + std::to_string(c.parameters) + "-parameter DLT from " +
                     std::to_string(c.points_used) + " points, RMS residual " + fixed(c.rms_residual_px, 3) +
                     " px, condition number " + fixed(c.condition_number, 1));
    double sum = 0.0, sum_loo = 0.0, worst = 0.0;
    int n = 0, n_loo = 0;
    std::string worst_point;
    for (const auto& r : outcome.set.residuals) {
      if (!r.camera.empty() || std::isnan(r.error_mm)) continue;
      sum += r.error_mm;
      ++n;
      if (r.error_mm > worst) {
        worst = r.error_mm;
        worst_point = r.point;
      }
      if (!std::isnan(r.loo_error_mm)) {
        sum_loo += r.loo_error_mm;
        ++n_loo;
      }
    }
    if (n > 0)
      ctx.log().info("control points reconstructed from all cameras: mean error " + fixed(sum / n, 2) + " mm (worst '" +
                     worst_point + "' " + fixed(worst, 2) + " mm); leave-one-out mean " +
                     fixed(n_loo ? sum_loo / n_loo : std::nan(""), 2) + " mm");
    for (const auto& note : outcome.notes) ctx.log().warn(note);
    if (parameters_ == 16)
      ctx.log().warn(
          "dlt_coefs.csv holds L1..L11 only (DLTdv's layout has no lens terms); calibration.yaml has all 16");

    auto set = std::make_shared<kinelab::CameraSet>(std::move(outcome.set));
    ctx.write_artifact("calibration.yaml", "DLT calibration of every camera (kinelab format 1, metres)",
                       [&](std::ostream& os) { kinelab::io::write_calibration_yaml(os, *set); });
    ctx.write_artifact("dlt_coefs.csv", "DLT coefficients L1..L11, one column per camera (DLTdv layout)",
                       [&](std::ostream& os) { kinelab::io::write_dlt_coefs_csv(os, *set); });
    ctx.write_artifact("calibration_residuals.csv",
                       "per control point: image residual per camera (px), object-space and leave-one-out error (mm)",
                       [&](std::ostream& os) { cal::write_residuals_csv(os, *set); });
    kinelab::Outputs out;
    out.add("calibration", std::shared_ptr<const kinelab::CameraSet>(std::move(set)));
    return out;
  }

  // The calibration's cameras are the keys of `image_points`.
  kinelab::OutputDescriptions describe(const kinelab::InputDescriptions&) const override {
    std::vector<std::string> cameras;
    for (const auto& [name, file] : images_) cameras.push_back(name);
    auto d = kinelab::DataDescription::camera_set(std::move(cameras));
    d.cameras_param = "image_points";
    kinelab::OutputDescriptions out;
    out.add("calibration", std::move(d));
    return out;
  }

 private:
  std::filesystem::path control_;
  std::vector<std::pair<std::string, std::filesystem::path>> images_;
  int parameters_;
  double units_per_metre_;
};

class CalibrateDltPlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    using kinelab::ParamSpec;
    static const kinelab::PluginInfo info{
        .name = "calibrate.dlt",
        .kind = kinelab::PluginKind::calibration,
        .version = "1.0.0",
        .summary = "DLT calibration of every camera from control points (11 or 16 parameters)",
        .doc =
            "Calibrates each camera by the direct linear transformation (Abdel-Aziz & Karara 1971) from control points of "
            "known position (`control_points`, CSV `name,X,Y,Z`) and their pixel coordinates in that camera's "
            "view (`image_points`, camera -> CSV `name,u,v`). A point a view does not show (absent, or empty/NaN "
            "u and v) is skipped for that view only. Coordinates are Hartley-normalised before the SVD solve, so "
            "`units` m, cm and mm give the same calibration; results are in metres. `parameters: 16` adds 3 "
            "radial and 2 decentering lens terms (L12..L16, Brown-Conrady in the DLT's normalised image "
            "coordinates), solved iteratively from the 11-parameter solution.\n\n"
            "Refuses, saying why and what to do: fewer than 6 usable points in a view (8 for 16 parameters), "
            "coplanar control points, an ill-conditioned system (with its condition number), a missing "
            "coordinate of a control point.\n\n"
            "Report (log, output and `calibration_residuals.csv`): per camera the RMS image residual and the "
            "condition number; per control point its image residual in each camera (px), the error of its "
            "position reconstructed from all cameras (mm) and the leave-one-out error (every camera recalibrated "
            "without the point, then the point reconstructed; mm).\n\n"
            "Artifacts: `calibration.yaml` (kinelab's format, read back by input.calibration), `dlt_coefs.csv` "
            "(11 rows x cameras, no header: DLTdv/easyWand layout, L1..L11 only, in the image points' pixel "
            "convention) and `calibration_residuals.csv`.",
        .inputs = {},
        .outputs = {{"calibration", kinelab::DataKind::camera_set, kinelab::Multiplicity::one,
                     "the calibrated cameras, in metres, with the residual report"}},
        .params = {ParamSpec::path("control_points", "CSV of the control points, header name,X,Y,Z").required(),
                   ParamSpec::path_map("image_points",
                                       "Camera name -> CSV of its image points, header name,u,v (px, top-left origin)")
                       .required(),
                   ParamSpec::integer("parameters",
                                      "DLT model: 11 (linear) or 16 (11 + 3 radial + 2 decentering lens terms)")
                       .range(11, 16)
                       .def(11),
                   ParamSpec::choice("units", "Unit of the control-point coordinates (results are in metres)",
                                     {"m", "cm", "mm"})
                       .def("m")},
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params, const kinelab::StageSetup&) const override {
    const auto parameters = params.integer("parameters");
    if (parameters != 11 && parameters != 16)
      throw kinelab::ParamError("parameters", "parameters must be 11 or 16, got " + std::to_string(parameters));
    auto images = params.path_map("image_points");
    if (images.empty())
      throw kinelab::ParamError("image_points", "give at least one camera: image_points: {left: left_cal.csv, ...}");
    for (const auto& [name, file] : images)
      if (name.empty()) throw kinelab::ParamError("image_points", "a camera name must not be empty");
    const std::string& units = params.string("units");
    const double units_per_metre = units == "mm" ? 1000.0 : units == "cm" ? 100.0 : 1.0;
    return std::make_unique<CalibrateDltStage>(params.path("control_points"), std::move(images),
                                               static_cast<int>(parameters), units_per_metre);
  }
};

}  // namespace

KINELAB_PLUGIN(CalibrateDltPlugin)
