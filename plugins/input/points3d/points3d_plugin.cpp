// input.points3d: 3D trajectories from kinelab's CSV format (what export.csv writes):
// `frame,time_s,<landmark>_X,<landmark>_Y,<landmark>_Z,...`, metres, empty cell = missing.
// The time_s column is optional; without it `fps` is required. See
// <kinelab/io/points3d_csv.hpp> for how fps is inferred from time_s.
#include <memory>

#include <kinelab/io/csv_header.hpp>
#include <kinelab/io/csv_table.hpp>
#include <kinelab/io/line_end_check.hpp>
#include <kinelab/io/points3d_csv.hpp>
#include <kinelab/kinelab.hpp>

namespace {

class Points3dStage final : public kinelab::Stage {
 public:
  Points3dStage(std::filesystem::path file, std::filesystem::path residuals, kinelab::io::Points3dReadOptions options)
      : file_(std::move(file)), residuals_(std::move(residuals)), options_(options) {}

  kinelab::Outputs run(const kinelab::Inputs&, kinelab::StageContext& ctx) override {
    kinelab::io::CsvReadOptions csv;
    csv.threads = ctx.threads();
    const auto table = kinelab::io::read_csv(file_, csv);
    kinelab::io::Points3dReadReport report;
    auto points = std::make_shared<kinelab::Points3D>(kinelab::io::read_points3d_csv(table, options_, &report));
    if (table.rows > 0)
      if (auto cut = kinelab::io::unterminated_last_line(file_, table.where(table.rows - 1))) ctx.log().warn(*cut);
    if (!residuals_.empty()) {
      const auto residuals = kinelab::io::read_csv(residuals_, csv);
      if (residuals.rows > 0)
        if (auto cut = kinelab::io::unterminated_last_line(residuals_, residuals.where(residuals.rows - 1)))
          ctx.log().warn(*cut);
      kinelab::io::read_residuals_csv(residuals, *points);
    }
    std::string timing = report.fps_inferred ? "fps " + kinelab::number_text(points->fps) + " inferred from time_s"
                                             : "fps " + kinelab::number_text(points->fps);
    if (!report.time_exact && report.max_time_error_s > 0)
      timing += " (time_s deviates up to " + kinelab::fixed_text(report.max_time_error_s * 1e9, 3) + " ns)";
    ctx.log().info(std::to_string(points->landmark_count()) + " landmarks, " + std::to_string(points->frames()) +
                   " frames from " + std::to_string(points->first_frame) + ", " + timing);
    kinelab::Outputs out;
    points->meta.set(kinelab::meta_keys::source_file, file_.string());
    out.add("points", std::move(points));
    return out;
  }

  // The landmarks of the file's header (frame,[time_s,]<landmark>_X,_Y,_Z).
  kinelab::OutputDescriptions describe(const kinelab::InputDescriptions&) const override {
    std::optional<std::vector<std::string>> landmarks;
    if (auto header = kinelab::io::try_read_csv_header(file_)) landmarks = kinelab::io::landmarks_of_header(header->back(), "xyz");
    kinelab::OutputDescriptions out;
    out.add("points", kinelab::DataDescription::points3d(std::move(landmarks)));
    return out;
  }

 private:
  std::filesystem::path file_, residuals_;
  kinelab::io::Points3dReadOptions options_;
};

class Points3dPlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    using kinelab::ParamSpec;
    static const kinelab::PluginInfo info{
        .name = "input.points3d",
        .kind = kinelab::PluginKind::input,
        .version = "1.0.0",
        .summary = "3D trajectories from a CSV file frame,time_s,<landmark>_X,<landmark>_Y,<landmark>_Z,...",
        .doc = "Reads kinelab's 3D CSV format (what export.csv writes): `frame`, optionally `time_s`, then "
               "`<landmark>_X,<landmark>_Y,<landmark>_Z` per landmark; an empty cell means missing. Frames the "
               "file skips become missing rows. With a `time_s` column the time of the first row is kept and "
               "the frame rate is inferred from it (set `fps` to check it instead); without one `fps` is "
               "required and the time of frame f is f / fps. `residuals` optionally reads the residuals file "
               "export.csv writes beside it (residual px and cameras used per landmark).",
        .inputs = {},
        .outputs = {{"points", kinelab::DataKind::points3d, kinelab::Multiplicity::one, "the 3D trajectories (m)"}},
        .params = {ParamSpec::path("file", "CSV file frame,[time_s,]<landmark>_X,<landmark>_Y,<landmark>_Z,...")
                       .required(),
                   ParamSpec::number("fps", "Frame rate; required when the file has no time_s column")
                       .unit("Hz")
                       .min(1e-9),
                   ParamSpec::choice("units", "Unit of the file's coordinates (converted to metres)",
                                     {"m", "cm", "mm"})
                       .def("m"),
                   ParamSpec::path("residuals",
                                   "Optional residuals CSV frame,time_s,<landmark>_residual_px,<landmark>_cameras")},
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params, const kinelab::StageSetup&) const override {
    kinelab::io::Points3dReadOptions options;
    if (params.has("fps")) options.fps = params.number("fps");
    const auto& units = params.string("units");
    options.metres_per_unit = units == "mm" ? 1e-3 : units == "cm" ? 1e-2 : 1.0;
    std::filesystem::path residuals;
    if (params.has("residuals")) residuals = params.path("residuals");
    return std::make_unique<Points3dStage>(params.path("file"), std::move(residuals), options);
  }
};

}  // namespace

KINELAB_PLUGIN(Points3dPlugin)
