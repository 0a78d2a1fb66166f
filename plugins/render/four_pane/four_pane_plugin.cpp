// render.four_pane: the three fixed planes and one free view of one instant in one image
// (Yamada et al. 1987, Fig. 9: the posture at takeoff), each pane projected (eq. 3), zoomed
// to one shared scale and clipped to its own pane (kinelab::render), drawn offscreen with VTK.
#include <algorithm>
#include <cmath>

#include <kinelab/kinelab.hpp>

#include "four_pane_canvas.hpp"
#include "four_pane_figure.hpp"
#include "four_pane_layout.hpp"
#include "four_pane_settings.hpp"
#include "event_marks.hpp"
#include "picture_params.hpp"
#include "vector_twins.hpp"
#include "x_display.hpp"

namespace {

using namespace kinelab_four_pane;
using kinelab::time_text;

constexpr const char* plugin_name = "render.four_pane";

// The row nearest to `t_s`; throws kinelab::DataError outside the trial (half a frame of slack).
Eigen::Index frame_at(const kinelab::Points3D& points, double t_s, const std::string& what) {
  if (points.frames() == 0) throw kinelab::DataError("the points have no frames to draw");
  if (!(points.fps > 0)) throw kinelab::DataError("the points have no frame rate (fps " + time_text(points.fps) + ")");
  const double first = points.time_s(0), last = points.time_s(points.frames() - 1), half = 0.5 / points.fps;
  if (!(t_s >= first - half && t_s <= last + half))
    throw kinelab::DataError("at: " + what + " = " + time_text(t_s) + " s is outside the trial (" + time_text(first) +
                             ".." + time_text(last) + " s)");
  const auto row = static_cast<Eigen::Index>(std::llround((t_s - points.t0_s) * points.fps));
  return std::clamp<Eigen::Index>(row, 0, points.frames() - 1);
}

class FourPaneStage final : public kinelab::Stage {
 public:
  explicit FourPaneStage(FourPaneSettings settings) : s_(std::move(settings)) {}

  kinelab::Outputs run(const kinelab::Inputs& inputs, kinelab::StageContext& ctx) override {
    const auto points = inputs.one<kinelab::Points3D>("points");
    const auto events = kinelab_draw::merge_event_inputs(inputs);
    const kinelab::BodyModel* model = ctx.model();
    if (!model) throw kinelab::DataError("render.four_pane needs the config's body model (its stick links)");
    const std::string at_text = s_.at.text("");
    const double t_s = kinelab_draw::resolve_time_bound(s_.at, "at", 0.0, events.list());
    const Eigen::Index frame = frame_at(*points, t_s, at_text);
    const FourPaneLayout layout = four_pane_layout(s_.width_px, s_.height_px);
    const FourPaneFigure figure = build_four_pane_figure(*points, *model, frame, events, s_, layout);
    const std::string instant = "t = " + time_text(points->time_s(frame)) + " s (frame " + std::to_string(points->first_frame + frame) +
                                (s_.at.event.empty() ? "" : ", " + at_text) + ")";
    const FourPaneText text{
        s_.title.empty() ? kinelab_draw::trial_name(points->meta, ctx.stage_id()) + ": the three planes and a free view" : s_.title,
        instant + "; every pane " + kinelab::fixed_text(figure.width_m, 2) + " m wide, one scale"};
    ctx.progress(0.5, "projected " + instant);
    kinelab_draw::require_x_server(plugin_name);  // before VTK opens a window: without X it aborts
    const std::string what = "four panes at " + instant + "; " + kinelab_draw::marked_events_text(figure.marked_events);
    ctx.write_artifact_file(s_.file, "four-pane picture (PNG): " + what, [&](const std::filesystem::path& temp) {
      draw_four_pane_picture(figure, layout, text, temp, {});
    });
    kinelab_draw::write_vector_twins(ctx, s_.file, "four-pane picture", what, s_.svg, s_.pdf,
                                     [&](const std::filesystem::path& temp, kinelab_draw::VectorFormat format) {
                                       draw_four_pane_picture(figure, layout, text, {}, temp, format);
                                     });
    ctx.progress(1.0, "drawn");
    ctx.log().info("drew " + what + " into " + s_.file + kinelab_draw::vector_twins_text(s_.svg, s_.pdf));
    return {};
  }

 private:
  FourPaneSettings s_;
};

class FourPanePlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    static const kinelab::PluginInfo info{
        .name = plugin_name,
        .kind = kinelab::PluginKind::renderer,
        .version = "1.1.0",
        .summary = "One instant in the three planes and a free view, one image, PNG and SVG (paper Fig. 9)",
        .doc = "The body model's stick links at the instant `at` (a time in s or, with an `events` input, an "
               "event with an optional offset: `takeoff`, `takeoff+0.04`, `touchdown before takeoff`; docs/config.md#event-times), in four panes: the sagittal "
               "(top left), frontal (top right) and transverse (bottom left) planes and a free view turned "
               "`phi_deg` about Y and `theta_deg` about x (paper eqs 1-3; bottom right). Every pane has the same "
               "scale, `width_m` metres across (default: the widest fit of the figure), its title, ticks and "
               "axis titles in m; one legend gives the sides (left blue, right red, the rest grey). Every line "
               "is projected, zoomed and clipped to its own pane (Cohen-Sutherland), so nothing crosses into "
               "another. Drawn offscreen with VTK: needs an X server (run under `xvfb-run -a`); without one the "
               "stage fails with that advice. `svg: true` also writes `<file stem>.svg`, lines and text as SVG "
               "elements. The `events` input takes several event lists (e.g. each foot's contacts), merged in "
               "time order; an event name in `at` means its first occurrence in time, `#k` the k-th. Every event of the trial "
               "is marked where it happened (a dot at its landmark at its own instant, the side's colour, name "
               "and time) in each pane that shows that place; the artifact's description lists them. `zoom_centres` "
               "with `width_m` puts each pane's centre at a given lab point (the viewer's saved four panes). "
               "`trajectory` landmarks draw their paths through every frame of the trial in every pane; "
               "`highlight` names links by their two landmarks (`[[left_hip, left_knee]]`), drawn thicker in cyan "
               "over the others, with a legend entry.",
        .inputs = {{"points", kinelab::DataKind::points3d, kinelab::Multiplicity::one, "3D landmarks"},
                   {"events", kinelab::DataKind::events, kinelab::Multiplicity::many,
                    "event lists (e.g. each foot's contacts), marked where they happened; their names `at` may give"}},
        .outputs = {},
        .params = four_pane_param_specs(),
        .needs_model = true,
        .needs_display = true,  // VTK draws through X: the host provides a display
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params, const kinelab::StageSetup& setup) const override {
    if (!setup.model)
      throw kinelab::Error("render.four_pane needs a body model (its stick links): set `model:` in the config");
    if (setup.model->links.empty())
      throw kinelab::Error("render.four_pane draws the body model's stick links, and model '" + setup.model->name +
                           "' has none (links:)");
    return std::make_unique<FourPaneStage>(parse_four_pane_settings(params, *setup.model));
  }
};

}  // namespace

KINELAB_PLUGIN(FourPanePlugin)
