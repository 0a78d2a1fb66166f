#include "quality_sections.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <kinelab/error.hpp>
#include <kinelab/io/csv_table.hpp>
#include <kinelab/io/points3d_csv.hpp>
#include <kinelab/json.hpp>
#include <kinelab/math/dlt.hpp>

#include "number_format.hpp"
#include "orientation_error.hpp"

namespace kinelab_report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Rms {
  double sum_sq = 0.0;
  std::size_t n = 0;
  void add(double v) {
    if (!std::isfinite(v)) return;
    sum_sq += v * v;
    ++n;
  }
  double value() const { return n ? std::sqrt(sum_sq / static_cast<double>(n)) : kNaN; }
};

std::string number_or_na(const kinelab::Value* v, int decimals) {
  return v && v->is_number() ? format_number(v->as_number(), decimals) : "n/a";
}

// Row of `set` whose time is `t` to half a sample, or -1.
Eigen::Index row_at(double t0_s, double fps, Eigen::Index rows, double t) {
  const double pos = (t - t0_s) * fps;
  const double nearest = std::round(pos);
  if (std::abs(pos - nearest) > 0.5 || nearest < 0 || nearest >= static_cast<double>(rows)) return -1;
  return static_cast<Eigen::Index>(nearest);
}

}  // namespace

Section calibration_section(const kinelab::CameraSet& cameras) {
  Section s{"calibration", "Calibration", {}, {}, {}};
  Table t{"Each camera's DLT fit to the control points", {"camera", "DLT parameters", "control points", "RMS image residual (px)", "condition number"}, {}};
  for (const auto& c : cameras.cameras)
    t.rows.push_back({c.name, std::to_string(c.parameters), std::to_string(c.points_used),
                      format_number(c.rms_residual_px, 2), format_number(c.condition_number, 1)});
  s.tables.push_back(std::move(t));
  Rms all, loo;
  double worst = -1.0;
  std::string worst_point;
  for (const auto& r : cameras.residuals) {
    if (!r.camera.empty()) continue;  // object-space rows have no camera
    all.add(r.error_mm);
    loo.add(r.loo_error_mm);
    if (std::isfinite(r.error_mm) && r.error_mm > worst) {
      worst = r.error_mm;
      worst_point = r.point;
    }
  }
  if (all.n)
    s.paragraphs.push_back("The control points reconstructed from all cameras lie " + format_number(all.value(), 2) +
                           " mm (RMS) from where they are, the worst '" + worst_point + "' " + format_number(worst, 2) +
                           " mm; calibrated without each point in turn (leave-one-out) " + format_number(loo.value(), 2) +
                           " mm RMS. Every point's residuals are in calibration_residuals.csv.");
  return s;
}

Section reconstruction_section(const kinelab::Points3D& points, const kinelab::CameraSet* cameras,
                               const std::vector<std::shared_ptr<const kinelab::Points2D>>& views) {
  Section s{"reconstruction", "Reconstruction", {}, {}, {}};
  Rms own;
  std::size_t reconstructed = 0, total = 0;
  for (Eigen::Index f = 0; f < points.frames(); ++f)
    for (Eigen::Index l = 0; l < points.landmark_count(); ++l) {
      ++total;
      if (points.has(f, l)) ++reconstructed;
      own.add(points.residual_px(f, l));
    }
  s.paragraphs.push_back(std::to_string(reconstructed) + " of " + std::to_string(total) + " landmark positions (" +
                         std::to_string(points.frames()) + " frames × " + std::to_string(points.landmark_count()) +
                         " landmarks at " + format_number(points.fps, 0) +
                         " Hz) were reconstructed; their reprojection residual is " + format_number(own.value(), 2) +
                         " px RMS over all cameras.");
  if (!cameras || views.empty()) return s;
  Table t{"Reprojection residual per camera: the distance between each camera's 2D point (on the common time base, "
          "as the reconstruction used it) and the projection of the reconstructed 3D point",
          {"camera", "points", "RMS residual (px)", "largest (px)"}, {}};
  for (const auto& view : views) {
    const kinelab::CameraCalibration* cam = cameras->find(view->camera);
    if (!cam) continue;
    Rms rms;
    double largest = 0.0;
    for (Eigen::Index f = 0; f < view->frames(); ++f) {
      const double t = view->t0_s + static_cast<double>(f) / view->fps;
      const Eigen::Index row = row_at(points.t0_s, points.fps, points.frames(), t);
      if (row < 0) continue;
      for (std::size_t l = 0; l < view->landmarks.size(); ++l) {
        const auto col = points.landmark_index(view->landmarks[l]);
        if (!col || !points.has(row, *col)) continue;
        const Eigen::Vector2d uv(view->uv_px(f, 2 * static_cast<Eigen::Index>(l)),
                                 view->uv_px(f, 2 * static_cast<Eigen::Index>(l) + 1));
        if (!uv.allFinite()) continue;
        const double r = kinelab::dlt::reprojection_residual_px(*cam, points.at(row, *col), uv);
        rms.add(r);
        largest = std::max(largest, r);
      }
    }
    t.rows.push_back({view->camera, std::to_string(rms.n), format_number(rms.value(), 2), format_number(largest, 2)});
  }
  s.tables.push_back(std::move(t));
  return s;
}

Section sync_section(const std::filesystem::path& sync_json) {
  Section s{"sync", "Synchronisation", {}, {}, {}};
  const std::string source = sync_json.filename().string();
  const kinelab::Value doc = kinelab::parse_json(kinelab::io::read_text_file(sync_json), sync_json.string());
  const kinelab::Value* cams = doc.find("cameras");
  if (!cams || !cams->is_list()) throw kinelab::DataError(sync_json.string() + ": no 'cameras' list");
  if (const kinelab::Value* m = doc.find("method"); m && m->is_string())
    s.paragraphs.push_back("The sync stage estimated each camera's sub-frame offset (" + source + "; method: " +
                           m->as_string() + "). The offset is in that camera's frames: the sync event is at the given "
                           "sync frame plus the offset.");
  Table t{"", {"camera", "reference", "sync frame given", "offset (frames)", "uncertainty (frames)",
               "residual before (px)", "residual after (px)"}, {}};
  for (const auto& c : cams->as_list()) {
    const kinelab::Value* name = c.find("camera");
    const kinelab::Value* ref = c.find("reference");
    const kinelab::Value* determined = c.find("determined");
    std::string offset = number_or_na(c.find("offset_frames"), 3);
    if (determined && determined->is_bool() && !determined->as_bool()) {
      const kinelab::Value* reason = c.find("reason");
      offset += " (not determined" + (reason && reason->is_string() ? ": " + reason->as_string() : std::string()) + ")";
    }
    t.rows.push_back({name && name->is_string() ? name->as_string() : "?",
                      ref && ref->is_bool() && ref->as_bool() ? "yes" : "no", number_or_na(c.find("sync_frame_used"), 2),
                      offset, number_or_na(c.find("uncertainty_frames"), 3),
                      number_or_na(c.find("residual_before_px"), 2), number_or_na(c.find("residual_after_px"), 2)});
  }
  s.tables.push_back(std::move(t));
  return s;
}

std::map<std::string, double> landmark_rmse_m(const kinelab::Points3D& points, const kinelab::Points3D& truth) {
  std::map<std::string, double> out;
  for (Eigen::Index l = 0; l < points.landmark_count(); ++l) {
    const std::string& name = points.landmarks[static_cast<std::size_t>(l)];
    const auto tl = truth.landmark_index(name);
    if (!tl) continue;
    Rms rms;
    for (Eigen::Index f = 0; f < points.frames(); ++f) {
      const Eigen::Index row = row_at(truth.t0_s, truth.fps, truth.frames(), points.time_s(f));
      if (row < 0 || !points.has(f, l) || !truth.has(row, *tl)) continue;
      rms.add((points.at(f, l) - truth.at(row, *tl)).norm());
    }
    out[name] = rms.value();
  }
  return out;
}

namespace {

// A segment whose three X–Y–x angles (<segment>_theta, _psi, _phi) all have a truth in one
// file gets one more row: the rotation between its computed and its true frame
// (orientation_error.hpp), the error that means something where Θ and Φ alone do not.
void add_orientation_rows(Table& t, Section& s, const SeriesLookup& series,
                          const std::vector<std::pair<std::string, std::filesystem::path>>& truth_series,
                          const std::map<std::filesystem::path, kinelab::io::CsvTable>& truth_tables) {
  auto file_of = [&](const std::string& name) -> const std::filesystem::path* {
    for (const auto& [n, f] : truth_series)
      if (n == name) return &f;
    return nullptr;
  };
  const std::string suffix = "_theta";
  bool any = false;
  for (const auto& [name, file] : truth_series) {
    if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string segment = name.substr(0, name.size() - suffix.size());
    const auto* psi_file = file_of(segment + "_psi");
    const auto* phi_file = file_of(segment + "_phi");
    if (!psi_file || !phi_file || *psi_file != file || *phi_file != file) continue;
    const kinelab::io::CsvTable& table = truth_tables.at(file);
    const auto time_col = table.column("time_s");
    const auto c_theta = table.column(segment + "_theta"), c_psi = table.column(segment + "_psi"),
               c_phi = table.column(segment + "_phi");
    if (!time_col || !c_theta || !c_psi || !c_phi) continue;  // the per-angle rows above name what is missing
    const EulerTriple computed{series.find(segment + "_theta", "truth_series." + segment + "_theta"),
                               series.find(segment + "_psi", "truth_series." + segment + "_psi"),
                               series.find(segment + "_phi", "truth_series." + segment + "_phi")};
    const std::size_t columns[3] = {*c_theta, *c_psi, *c_phi};
    const auto errors = orientation_errors_deg(computed, table, *time_col, columns);
    Rms rms;
    double largest = 0.0;
    for (double e : errors) {
      rms.add(e);
      largest = std::max(largest, e);
    }
    t.rows.push_back({segment + " orientation (X–Y–x frame)", file.filename().string(), std::to_string(rms.n),
                      format_with_unit(rms.value(), "deg"), format_with_unit(errors.empty() ? kNaN : largest, "deg")});
    any = true;
  }
  if (any)
    s.paragraphs.push_back(
        "An orientation row compares the segment's frame with the true one: the angle of the rotation between "
        "them. Read it rather than the rows of Θ and Φ: near Ψ = 180° (gimbal lock) Θ and Φ are each "
        "ill-defined, only Θ − Φ is, and (Θ, Ψ, Φ) and (Θ + 180°, −Ψ, Φ + 180°) describe the same frame, so a "
        "per-angle difference can read 180° where the frame is right.");
}

}  // namespace

Section truth_section(const kinelab::Points3D* points, const std::optional<std::filesystem::path>& truth_points,
                      const SeriesLookup& series,
                      const std::vector<std::pair<std::string, std::filesystem::path>>& truth_series) {
  Section s{"truth", "Error against the truth", {}, {}, {}};
  if (truth_points && points) {
    const kinelab::Points3D truth = kinelab::io::read_points3d_csv(kinelab::io::read_csv(*truth_points), {});
    const auto rmse = landmark_rmse_m(*points, truth);
    Table t{"3D error of each landmark against " + truth_points->filename().string() + " (RMS over the frames both have)",
            {"landmark", "RMSE (mm)"}, {}};
    Rms all;
    for (const auto& name : points->landmarks)
      if (auto it = rmse.find(name); it != rmse.end()) {
        t.rows.push_back({name, format_number(it->second * 1000.0, 1)});
        all.add(it->second);  // RMS of per-landmark RMSEs: every landmark counts alike
      }
    s.paragraphs.push_back("Over all landmarks the 3D error is " + format_number(all.value() * 1000.0, 1) +
                           " mm (root mean square of the landmarks' RMSEs).");
    s.tables.push_back(std::move(t));
  }
  if (!truth_series.empty()) {
    Table t{"Series against their truth (angle errors wrapped to ±180°)", {"series", "truth file", "samples", "RMSE", "largest error"}, {}};
    // Each truth file is read once, however many series it holds (thigh_euler.csv: three).
    std::map<std::filesystem::path, kinelab::io::CsvTable> truth_tables;
    for (const auto& [name, file] : truth_series)
      if (!truth_tables.contains(file)) truth_tables.emplace(file, kinelab::io::read_csv(file));
    for (const auto& [name, file] : truth_series) {
      const SeriesRef ref = series.find(name, "truth_series." + name);
      const kinelab::io::CsvTable& table = truth_tables.at(file);
      const auto time_col = table.column("time_s");
      if (!time_col) throw kinelab::DataError(file.string() + ": no time_s column");
      std::optional<std::size_t> value_col = table.column(name);
      if (!value_col && table.columns == 2) value_col = *time_col == 0 ? 1 : 0;
      if (!value_col)
        throw kinelab::DataError(file.string() + ": no column '" + name + "' (and more than one value column)");
      const bool angle = ref.info().unit == "deg";
      Rms rms;
      double largest = 0.0;
      for (std::size_t r = 0; r < table.rows; ++r) {
        const double t_s = table.at(r, *time_col);
        const Eigen::Index row = row_at(ref.set->t0_s, ref.set->fps, ref.set->frames(), t_s);
        if (row < 0) continue;
        double err = ref.set->values(row, ref.column) - table.at(r, *value_col);
        if (angle) err = std::remainder(err, 360.0);  // 179° against −179° is 2° off, not 358°
        rms.add(err);
        if (std::isfinite(err)) largest = std::max(largest, std::abs(err));
      }
      const std::string unit = ref.info().unit;
      t.rows.push_back({name, file.filename().string(), std::to_string(rms.n), format_with_unit(rms.value(), unit),
                        format_with_unit(largest, unit)});
    }
    add_orientation_rows(t, s, series, truth_series, truth_tables);
    s.tables.push_back(std::move(t));
  }
  return s;
}

}  // namespace kinelab_report
