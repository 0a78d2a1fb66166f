// render.plot: named time series against time as a line chart (Yamada et al. 1987, Figs 11
// and 12: the knee angle, the thigh's Euler angles), with units on the axes, a legend and
// events as labelled vertical lines; VTK's charts, offscreen, PNG and vector SVG.
#include <kinelab/kinelab.hpp>

#include "picture_params.hpp"
#include "plot_chart.hpp"
#include "plot_data.hpp"
#include "plot_settings.hpp"
#include "vector_twins.hpp"
#include "x_display.hpp"

namespace {

using namespace kinelab_plot;

constexpr const char* plugin_name = "render.plot";

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

class PlotStage final : public kinelab::Stage {
 public:
  explicit PlotStage(PlotSettings settings) : s_(std::move(settings)) {}

  kinelab::Outputs run(const kinelab::Inputs& inputs, kinelab::StageContext& ctx) override {
    const auto sets = inputs.all<kinelab::SeriesSet>("series");
    const auto events = kinelab_draw::merge_event_inputs(inputs);
    const PlotData data = build_plot_data(sets, events, s_);
    std::string title = s_.title;
    if (title.empty()) {
      title = kinelab_draw::trial_name(sets.front()->meta, ctx.stage_id()) + ": " + joined(s_.series);
    }
    std::size_t gaps = 0;
    for (const auto& l : data.lines) gaps += l.runs.empty() ? 0 : l.runs.size() - 1;
    const std::string what = joined(s_.series) + ", " + kinelab::time_text(data.from_s) + ".." +
                             kinelab::time_text(data.to_s) + " s, " + std::to_string(data.markers.size()) +
                             " event markers" + (gaps ? ", " + std::to_string(gaps) + " gaps" : "") + "; " +
                             kinelab_draw::marked_events_text(data.markers);
    kinelab_draw::require_x_server(plugin_name);  // before VTK opens a window: without X it aborts
    ctx.write_artifact_file(s_.file, "plot (PNG): " + what, [&](const std::filesystem::path& temp) {
      draw_plot(data, title, s_.x_label, s_.width_px, s_.height_px, temp, {});
    });
    kinelab_draw::write_vector_twins(ctx, s_.file, "plot", what, s_.svg, s_.pdf,
                                     [&](const std::filesystem::path& temp, kinelab_draw::VectorFormat format) {
                                       draw_plot(data, title, s_.x_label, s_.width_px, s_.height_px, {}, temp, format);
                                     });
    ctx.log().info("plotted " + what + " into " + s_.file + kinelab_draw::vector_twins_text(s_.svg, s_.pdf));
    return {};
  }

  // The plotted series must arrive on the series input (at validate time, with did-you-mean).
  kinelab::OutputDescriptions describe(const kinelab::InputDescriptions& inputs) const override {
    const auto known = inputs.series_names("series");
    for (const auto& name : s_.series) kinelab::require_known_name("series", name, known, "series");
    return {};
  }

 private:
  PlotSettings s_;
};

class PlotPlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    static const kinelab::PluginInfo info{
        .name = plugin_name,
        .kind = kinelab::PluginKind::renderer,
        .version = "1.1.0",
        .summary = "Named time series against time as a line chart, PNG and SVG (paper Figs 11 and 12)",
        .doc = "The `series` (names, from any series inputs; several per plot, each in its own colour and in "
               "the legend) against time from `from` to `to` (times in s or, with an `events` input, events "
               "with an optional offset, docs/config.md#event-times), with the value axis titled by the series' names and units (or "
               "`y_label`) and fixed to `y_range` when given (the paper's degree ranges). A missing sample (NaN) "
               "leaves a gap in its line. The `events` input takes several event lists (e.g. each foot's "
               "contacts), merged in time order. Events in the window (all, or those named in `events`) are dashed "
               "vertical lines in a tint of their side's colour (the list's meta `landmark`: left blue, right red, "
               "else grey), labelled with their name and time in that colour, stacked where neighbours would "
               "overlap. A series name the inputs do not carry fails "
               "validation at `series`, with a suggestion. Drawn with VTK's charts offscreen: needs an X server "
               "(run under `xvfb-run -a`); without one the stage fails with that advice. `svg: true` also writes "
               "`<file stem>.svg`, fully vector (lines, axes, text).",
        .inputs = {{"series", kinelab::DataKind::series, kinelab::Multiplicity::many, "time series to plot"},
                   {"events", kinelab::DataKind::events, kinelab::Multiplicity::many,
                    "event lists (e.g. each foot's contacts) to mark; their names `from`/`to` may give"}},
        .outputs = {},
        .params = plot_param_specs(),
        .needs_display = true,  // VTK draws through X: the host provides a display
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params, const kinelab::StageSetup&) const override {
    return std::make_unique<PlotStage>(parse_plot_settings(params));
  }
};

}  // namespace

KINELAB_PLUGIN(PlotPlugin)
