// render.stick: a stroboscopic stick-picture sequence of one view (Yamada et al. 1987,
// section 3, Figs 8 and 10): the model's links every interval_s, projected by eq. 3,
// zoomed and clipped to the pane (kinelab::render), drawn offscreen with VTK.
#include <kinelab/kinelab.hpp>

#include "event_marks.hpp"
#include "picture_params.hpp"
#include "stick_canvas.hpp"
#include "stick_figure.hpp"
#include "frame_sampling.hpp"
#include "stick_settings.hpp"
#include "vector_twins.hpp"
#include "x_display.hpp"

namespace {

using namespace kinelab_stick;
using kinelab::time_text;

constexpr const char* plugin_name = "render.stick";

std::string default_title(const kinelab::Points3D& points, const StickSettings& s, const std::string& stage_id) {
  return kinelab_draw::trial_name(points.meta, stage_id) + ": stick pictures, " + s.view_label;
}

class StickStage final : public kinelab::Stage {
 public:
  explicit StickStage(StickSettings settings) : s_(std::move(settings)) {}

  kinelab::Outputs run(const kinelab::Inputs& inputs, kinelab::StageContext& ctx) override {
    const auto points = inputs.one<kinelab::Points3D>("points");
    const auto events = kinelab_draw::merge_event_inputs(inputs);
    const kinelab::BodyModel* model = ctx.model();
    if (!model) throw kinelab::DataError("render.stick needs the config's body model (its stick links)");
    const Sampling sampling = sample_frames(*points, events.list(), s_.from, s_.to, s_.interval_s, ctx.log());
    const CanvasLayout layout = canvas_layout(s_.width_px, s_.height_px);
    const std::size_t n = sampling.frames.size();
    const StickFigure figure =
        build_stick_figure(*points, *model, sampling, events, s_, layout.pane(), [&](std::size_t k) {
          ctx.progress(static_cast<double>(k + 1) / static_cast<double>(n),
                       "frame " + std::to_string(k + 1) + " of " + std::to_string(n));
          if (ctx.stop_requested())
            throw kinelab::Error("stopped on request after frame " + std::to_string(k + 1) + " of " + std::to_string(n));
        });
    CanvasText text{s_.title.empty() ? default_title(*points, s_, ctx.stage_id()) : s_.title,
                    std::to_string(figure.frames_drawn) + " frames every " + interval_text(s_.interval_s) + ", " +
                        time_text(sampling.from_s) + " to " + time_text(sampling.to_s) + " s (" +
                        s_.from.text("start") + " to " + s_.to.text("end") + ")",
                    s_.trajectory};
    kinelab_draw::require_x_server(plugin_name);  // before VTK opens a window: without X it aborts the process
    const std::string what = std::to_string(figure.frames_drawn) + " frames, " + s_.view_label + ", " +
                             time_text(sampling.from_s) + ".." + time_text(sampling.to_s) + " s every " +
                             interval_text(s_.interval_s) + "; " +
                             kinelab_draw::marked_events_text(figure.marked_events);
    ctx.write_artifact_file(s_.file, "stick pictures (PNG): " + what, [&](const std::filesystem::path& temp) {
      draw_stick_picture(figure, layout, text, temp, {});
    });
    kinelab_draw::write_vector_twins(ctx, s_.file, "stick pictures", what, s_.svg, s_.pdf,
                                     [&](const std::filesystem::path& temp, kinelab_draw::VectorFormat format) {
                                       draw_stick_picture(figure, layout, text, {}, temp, format);
                                     });
    ctx.log().info("drew " + what + " into " + s_.file + kinelab_draw::vector_twins_text(s_.svg, s_.pdf));
    return {};
  }

  // The followed and traced landmarks must be in the input points.
  kinelab::OutputDescriptions describe(const kinelab::InputDescriptions& inputs) const override {
    kinelab_draw::require_view_landmarks(s_, inputs);
    return {};
  }

 private:
  StickSettings s_;
};

class StickPlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    static const kinelab::PluginInfo info{
        .name = plugin_name,
        .kind = kinelab::PluginKind::renderer,
        .version = "1.1.0",
        .summary = "Stroboscopic stick pictures of one view, PNG and SVG (paper Figs 8 and 10)",
        .doc = "The body model's stick links in every frame from `from` to `to`, one every `interval_s` "
               "(floor((to - from) / interval_s) + 1 frames), superimposed in one picture seen from a viewpoint "
               "turned `phi_deg` about Y and `theta_deg` about x (the paper's eqs 1-3; default its Fig. 8 view "
               "phi 45, theta -45) or a fixed `plane`. Left-side links (both landmarks left_*) are blue, right "
               "ones red, the rest grey; `trajectory` landmarks draw their paths through every frame of the "
               "window (`trajectory_over: trial`: through every frame of the trial). `highlight` names links by their "
               "two landmarks (`[[left_hip, left_knee], [left_knee, left_ankle]]`); they are drawn thicker in cyan "
               "over the others, with a legend entry. The picture fits every drawn frame, or zooms on "
               "`zoom_centre` or on the mean position "
               "of the `follow` landmark with `zoom_width_m` (Fig. 10). Every line is projected, zoomed and "
               "clipped to the pane (Cohen-Sutherland) before it is drawn. `from`/`to` are times in s or, with "
               "an `events` input, events with an optional offset (`takeoff-0.2`, `touchdown before takeoff#2`; docs/config.md#event-times). Drawn offscreen with "
               "VTK: needs an X server (run under `xvfb-run -a`); without one the stage fails with that advice. "
               "`svg: true` also writes `<file stem>.svg`, with lines and text as SVG elements. "
               "The `events` input takes several event lists (e.g. each foot's contacts: "
               "`events: [contacts, contacts_right]`), merged in time order; an event name in `from`/`to` means its "
               "first occurrence in time, `#k` the k-th. Every event in the window is marked by a dot at its landmark (the "
               "list's meta `landmark`, which events.detect sets; else the lowest landmark) in the frame nearest "
               "it, in the side's colour, labelled with name and time; the artifact's description lists them.",
        .inputs = {{"points", kinelab::DataKind::points3d, kinelab::Multiplicity::one, "3D landmarks"},
                   {"events", kinelab::DataKind::events, kinelab::Multiplicity::many,
                    "event lists (e.g. each foot's contacts), marked in the window; their names `from`/`to` may give"}},
        .outputs = {},
        .params = stick_param_specs(),
        .needs_model = true,
        .needs_display = true,  // VTK draws through X: the host provides a display
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params, const kinelab::StageSetup& setup) const override {
    if (!setup.model) throw kinelab::Error("render.stick needs a body model (its stick links): set `model:` in the config");
    return std::make_unique<StickStage>(parse_stick_settings(params, *setup.model));
  }
};

}  // namespace

KINELAB_PLUGIN(StickPlugin)
