// report.html: report.md and a self-contained report.html of a run: the findings a config
// lists checked against the run's series, the gimbal-lock explanation with Euler and Cardan
// views, a table of measures, calibration / reconstruction / sync / truth quality, an
// interactive stick view and every figure earlier stages drew.
#include <sstream>

#include <kinelab/kinelab.hpp>

#include "report_builder.hpp"
#include "report_settings.hpp"
#include "report_writers.hpp"

namespace {

using kinelab::DataKind;
using kinelab::Multiplicity;
using kinelab::ParamSpec;

class ReportStage final : public kinelab::Stage {
 public:
  explicit ReportStage(kinelab_report::ReportSettings s) : s_(std::move(s)) {}

  kinelab::Outputs run(const kinelab::Inputs& inputs, kinelab::StageContext& ctx) override {
    kinelab_report::ReportInputs in;
    in.points = inputs.optional<kinelab::Points3D>("points");
    in.reconstruction = inputs.optional<kinelab::Points3D>("reconstruction");
    in.views = inputs.all<kinelab::Points2D>("views");
    in.calibration = inputs.optional<kinelab::CameraSet>("calibration");
    in.series = inputs.all<kinelab::SeriesSet>("series");
    in.tables = inputs.all<kinelab::SeriesSet>("tables");
    in.events = inputs.all<kinelab::EventList>("events");
    std::vector<std::string> notes;
    const auto content = kinelab_report::build_report(s_, in, ctx.run_artifacts(), ctx.model(), notes);
    for (const auto& n : notes) ctx.log().info(n);
    const auto md = ctx.write_artifact(s_.file + ".md", "the report (Markdown; figures linked beside it)",
                                       [&](std::ostream& out) { kinelab_report::write_markdown(out, content); });
    const auto html = ctx.write_artifact(s_.file + ".html",
                                         "the report, one self-contained page (figures embedded, interactive stick view)",
                                         [&](std::ostream& out) { kinelab_report::write_html(out, content); });
    ctx.log().info(std::to_string(content.sections.size()) + " sections, " + std::to_string(content.figures.size()) +
                   " figures, " + std::to_string(content.findings_holding) + " of " + std::to_string(content.findings) +
                   " findings hold; " + html.string() + " (and " + md.filename().string() + ")");
    return {};
  }

  // Names the config gives are checked against what will arrive, where the inputs tell.
  kinelab::OutputDescriptions describe(const kinelab::InputDescriptions& inputs) const override {
    const auto known = inputs.series_names("series");
    for (const auto& f : s_.findings)
      for (const auto& name : f.series) kinelab::require_known_name("series", name, known, "findings");
    if (s_.gimbal) {
      for (const auto* name : {&s_.gimbal->theta, &s_.gimbal->psi, &s_.gimbal->phi})
        kinelab::require_known_name("series", *name, known, "gimbal");
      for (const auto& name : s_.gimbal->cardan) kinelab::require_known_name("series", name, known, "gimbal");
    }
    for (const auto& [name, file] : s_.truth_series) kinelab::require_known_name("series", name, known, "truth_series", name);
    return {};
  }

 private:
  kinelab_report::ReportSettings s_;
};

class ReportPlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    static const kinelab::PluginInfo info{
        .name = "report.html",
        .kind = kinelab::PluginKind::exporter,
        .version = "1.1.0",
        .summary = "A run's report: report.md and one self-contained report.html (findings, measures, quality, "
                   "figures, interactive stick view)",
        .doc =
            "Writes `<file>.md` and `<file>.html`. The page holds everything (figures as data: URIs, charts as inline "
            "SVG, the stick view as plain script; no link to anything outside it). Sections, each present when its "
            "input is: the `findings` checked against the `series` inputs (check `value`: the series at `at` is "
            "`expected` ± `tolerance`; `minimum`: the smallest value between `from` and `to` is `expected` ± "
            "`tolerance`, with `at`: within `time_tolerance` s of it; `rises`: higher at `to` than at `from`; "
            "`varies_most`: each series changes faster, in mean |change| per second, between `from` and `to` than "
            "outside; `view` labels the angle convention), the `gimbal` explanation (Euler series [theta, psi, phi] "
            "with this run's numbers near Ψ = 180° (`near_deg`, default 15), beside the `cardan` series), the "
            "`tables` (SeriesSets "
            "of one row: each series one measure with its unit and, as description, how it was found), the "
            "calibration's residuals per camera, the reprojection residual per camera of `reconstruction` (or "
            "`points`) in the `views`, the sync offsets of the `sync_file` an earlier stage wrote, the error against "
            "`truth_points` and `truth_series`, the interactive stick view of `points` (the paper's axonometric "
            "projection, φ/θ sliders, play and step, events on the time line; links and side colours from the body "
            "model), and the `figures` (default: every PNG earlier stages wrote, and every SVG without a PNG twin). "
            "Times are seconds or events: `takeoff`, `takeoff+0.4`, `right:touchdown#2` (label from `event_labels`, "
            "the 2nd touchdown of that list), `right:touchdown after takeoff` (docs/config.md#event-times). Give the stages whose figures it embeds under `after:` "
            "(docs/config.md) so they run first. docs/hurdling.md walks through the stock report.",
        .inputs = {{"points", DataKind::points3d, Multiplicity::optional, "3D points: stick view, truth error"},
                   {"reconstruction", DataKind::points3d, Multiplicity::optional,
                    "the unfiltered reconstruction, for its residuals (default: points)"},
                   {"views", DataKind::points2d, Multiplicity::many, "2D points per camera on the common time base"},
                   {"calibration", DataKind::camera_set, Multiplicity::optional, "the cameras and their residuals"},
                   {"series", DataKind::series, Multiplicity::many, "time series the findings read"},
                   {"tables", DataKind::series, Multiplicity::many, "tables of measures (one row each)"},
                   {"events", DataKind::events, Multiplicity::many, "event lists (named by event_labels)"}},
        .outputs = {},
        .params = {ParamSpec::string("title", "Title of the report").def("kinelab report"),
                   ParamSpec::string("file", "Base name of the files: <file>.md and <file>.html").def("report"),
                   ParamSpec::string("measures_heading", "Heading of the tables of measures").def("Measures"),
                   ParamSpec::string_list("event_labels", "Labels of the events inputs, in input order (for label:event)"),
                   ParamSpec::any("findings",
                                  "List of {statement, series, check, at, from, to, expected, tolerance, time_tolerance, view}"),
                   ParamSpec::any("gimbal", "{euler: [theta, psi, phi], cardan: [series...], from, to, near_deg}"),
                   ParamSpec::path("truth_points", "Points CSV of the true 3D landmarks (frame,time_s,<l>_X,...)"),
                   ParamSpec::path_map("truth_series", "Series name -> CSV with time_s and the true values"),
                   ParamSpec::string_list("figures", "Artifact names of the pictures to embed, in order (default: all)"),
                   ParamSpec::string("sync_file", "Artifact name of the sync stage's report").def("sync.json"),
                   ParamSpec::number("phi_deg", "First φ of the interactive view").unit("deg").range(-180, 180).def(45.0),
                   ParamSpec::number("theta_deg", "First θ of the interactive view").unit("deg").range(-90, 90).def(-45.0),
                   ParamSpec::number_map("decimals", "Unit -> decimals shown (default m 2, s 3, deg 1, m/s 2)")},
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params, const kinelab::StageSetup&) const override {
    return std::make_unique<ReportStage>(kinelab_report::read_settings(params));
  }
};

}  // namespace

KINELAB_PLUGIN(ReportPlugin)
