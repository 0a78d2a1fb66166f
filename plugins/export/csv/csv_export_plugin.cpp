// export.csv: writes 3D trajectories and time series as CSV files in the run's output
// folder (through StageContext::write_artifact, atomically).
//
// Files, with `prefix` (default empty; may hold a folder, e.g. "csv/trial1_"):
//   <prefix>points3d.csv            frame,time_s,<landmark>_X,<landmark>_Y,<landmark>_Z,...  (m)
//   <prefix>points3d_residuals.csv  frame,time_s,<landmark>_residual_px,<landmark>_cameras,...
//   <prefix>series.csv              frame,time_s,<series>,...   (one column per series)
//   <prefix>series.json             units and descriptions of series.csv's columns
//   <prefix>events.csv              time_s,event,detail   (every event of every input, in time order)
// Times (time_s) have 15 significant digits (kinelab::time_text), so no float noise.
// Series sets on different time bases (another fps) cannot share rows: the first time base
// goes to series.csv, each further one to series_2.csv, series_3.csv, ... (each with its
// JSON). Missing values are empty cells; numbers are written in the shortest form that
// reads back to the same double (input.points3d reads the points file back exactly).
#include <algorithm>
#include <memory>
#include <ostream>

#include <kinelab/io/csv_writer.hpp>
#include <kinelab/io/points3d_csv.hpp>
#include <kinelab/io/series_csv.hpp>
#include <kinelab/kinelab.hpp>

namespace {

class CsvExportStage final : public kinelab::Stage {
 public:
  CsvExportStage(std::string prefix, bool residuals, int decimals_m, int decimals_px, int decimals_series)
      : prefix_(std::move(prefix)),
        residuals_(residuals),
        decimals_m_(decimals_m),
        decimals_px_(decimals_px),
        decimals_series_(decimals_series) {}

  kinelab::Outputs run(const kinelab::Inputs& inputs, kinelab::StageContext& ctx) override {
    const auto points = inputs.optional<kinelab::Points3D>("points");
    const auto series = inputs.all<kinelab::SeriesSet>("series");
    const auto events = inputs.all<kinelab::EventList>("events");
    if (!points && series.empty() && events.empty())
      throw kinelab::DataError("export.csv received nothing to write; list a stage that gives Points3D, Series "
                               "or Events under `inputs:`");
    if (points) {
      ctx.write_artifact(prefix_ + "points3d.csv", "3D landmark positions (m)",
                         [&](std::ostream& out) { kinelab::io::write_points3d_csv(out, *points, ctx.threads(), decimals_m_); });
      if (residuals_)
        ctx.write_artifact(prefix_ + "points3d_residuals.csv", "reconstruction residual (px) and cameras used",
                           [&](std::ostream& out) { kinelab::io::write_residuals_csv(out, *points, ctx.threads(), decimals_px_); });
      ctx.log().info("wrote " + std::to_string(points->landmark_count()) + " landmarks x " +
                     std::to_string(points->frames()) + " frames");
    }
    if (!series.empty()) write_series(series, ctx);
    if (!events.empty()) write_events(events, ctx);
    return {};
  }

 private:
  void write_events(const std::vector<std::shared_ptr<const kinelab::EventList>>& lists,
                    kinelab::StageContext& ctx) const {
    std::vector<const kinelab::Event*> all;
    for (const auto& l : lists)
      for (const auto& e : l->events) all.push_back(&e);
    std::stable_sort(all.begin(), all.end(), [](const auto* a, const auto* b) { return a->time_s < b->time_s; });
    ctx.write_artifact(prefix_ + "events.csv", "events (s)", [&](std::ostream& out) {
      std::string text = "time_s,event,detail\n";
      for (const auto* e : all) {
        text += kinelab::time_text(e->time_s);
        text += ',';
        kinelab::io::append_cell_text(text, e->name);
        text += ',';
        kinelab::io::append_cell_text(text, e->detail);
        text += '\n';
      }
      out << text;
    });
    ctx.log().info("wrote " + std::to_string(all.size()) + " events to " + prefix_ + "events.csv");
  }

  void write_series(const std::vector<std::shared_ptr<const kinelab::SeriesSet>>& series,
                    kinelab::StageContext& ctx) const {
    // Group the sets by time base, in input order.
    std::vector<std::vector<const kinelab::SeriesSet*>> groups;
    for (const auto& s : series) {
      if (!(s->fps > 0.0)) throw kinelab::DataError("a series set has no frame rate (fps " + kinelab::number_text(s->fps) + ")");
      bool placed = false;
      for (auto& g : groups)
        if (kinelab::io::same_time_base(*g.front(), *s)) {
          g.push_back(s.get());
          placed = true;
          break;
        }
      if (!placed) groups.push_back({s.get()});
    }
    // One name per column across a file.
    for (const auto& g : groups) {
      std::vector<std::string> names;
      for (const auto* set : g)
        for (const auto& info : set->series) {
          for (const auto& n : names)
            if (n == info.name)
              throw kinelab::DataError("two inputs both give a series named '" + info.name +
                                       "'; give the stages different `name`s");
          names.push_back(info.name);
        }
    }
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const std::string base = prefix_ + (g == 0 ? "series" : "series_" + std::to_string(g + 1));
      const std::string csv_name = base + ".csv";
      const auto& sets = groups[g];
      ctx.write_artifact(csv_name, "time series", [&](std::ostream& out) { kinelab::io::write_series_csv(out, sets, decimals_series_); });
      const std::string file_only = std::filesystem::path(csv_name).filename().string();
      ctx.write_artifact(base + ".json", "units and descriptions of " + csv_name,
                         [&](std::ostream& out) { kinelab::io::write_series_json(out, sets, file_only); });
      std::size_t columns = 0;
      for (const auto* s : sets) columns += s->series.size();
      ctx.log().info("wrote " + std::to_string(columns) + " series to " + csv_name + " (" +
                     kinelab::number_text(sets.front()->fps) + " Hz)");
    }
  }

  std::string prefix_;
  bool residuals_;
  int decimals_m_;   // -1: shortest exact form
  int decimals_px_;
  int decimals_series_;  // -1: shortest exact form
};

class CsvExportPlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    using kinelab::ParamSpec;
    static const kinelab::PluginInfo info{
        .name = "export.csv",
        .kind = kinelab::PluginKind::exporter,
        .version = "1.0.0",
        .summary = "Writes 3D trajectories, residuals, time series and events as CSV files",
        .doc = "Writes, in the run's output folder: `<prefix>points3d.csv` "
               "(`frame,time_s,<landmark>_X,<landmark>_Y,<landmark>_Z`, metres), `<prefix>points3d_residuals.csv` "
               "(`frame,time_s,<landmark>_residual_px,<landmark>_cameras`), `<prefix>series.csv` "
               "(`frame,time_s,<series>...`, one column per series) and `<prefix>series.json` (each column's "
               "unit and description). Series on another time base go to `series_2.csv`, ... Missing values "
               "are empty cells; numbers use the shortest form that reads back exactly (input.points3d reads "
               "the points file back), or the digits `decimals` and `series_decimals` ask for; `time_s` has "
               "15 significant digits (no float noise such as 0.22000000000000003). Events go to `<prefix>events.csv` (`time_s,event,detail`, in time order).",
        .inputs = {{"points", kinelab::DataKind::points3d, kinelab::Multiplicity::optional, "3D trajectories"},
                   {"series", kinelab::DataKind::series, kinelab::Multiplicity::many, "time series"},
                   {"events", kinelab::DataKind::events, kinelab::Multiplicity::many, "events such as takeoff and touchdown"}},
        .outputs = {},
        .params = {ParamSpec::string("prefix",
                                     "Prefix of the file names in the output folder; may name a folder, e.g. "
                                     "csv/trial1_")
                       .def(""),
                   ParamSpec::boolean("residuals", "Also write <prefix>points3d_residuals.csv").def(true),
                   ParamSpec::integer("decimals",
                                      "Digits after the point for positions in metres (6 = micrometres) and "
                                      "residuals in px (decimals - 2); unset: the shortest form that reads back "
                                      "exactly. Fixed digits write faster and smaller files.")
                       .range(0, 15),
                   ParamSpec::integer("series_decimals",
                                      "Digits after the point for the values in series.csv (in each series' own "
                                      "unit, e.g. 2 for deg = 0.01 deg); unset: the shortest form that reads back "
                                      "exactly")
                       .range(0, 15)},
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params, const kinelab::StageSetup&) const override {
    const auto& prefix = params.string("prefix");
    if (!prefix.empty() && (prefix.front() == '/' || prefix.find("..") != std::string::npos))
      throw kinelab::ParamError("prefix", "prefix '" + prefix + "' must stay inside the output folder (no leading / or ..)");
    const int decimals = params.has("decimals") ? static_cast<int>(params.integer("decimals")) : -1;
    const int series_decimals = params.has("series_decimals") ? static_cast<int>(params.integer("series_decimals")) : -1;
    return std::make_unique<CsvExportStage>(prefix, params.boolean("residuals"), decimals,
                                            decimals < 0 ? -1 : std::max(0, decimals - 2), series_decimals);
  }
};

}  // namespace

KINELAB_PLUGIN(CsvExportPlugin)
