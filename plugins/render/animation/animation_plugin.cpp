// render.animation: every frame of one view as a stick picture with its time stamp and frame
// number (Yamada et al. 1987, section 3: the views of eqs 1-3, zoomed and clipped by
// kinelab::render), painted with VTK's Context2D API on the CPU (RasterDevice2D) in one
// canvas kept for all frames, written as a PNG sequence and/or an MP4 made by ffmpeg (frames
// piped to it, no shell).
#include <kinelab/kinelab.hpp>

#include "animation_figure.hpp"
#include "animation_settings.hpp"
#include "canvas_layout.hpp"
#include "context_output.hpp"
#include "event_marks.hpp"
#include "ffmpeg_pipe.hpp"
#include "frame_sampling.hpp"
#include "picture_params.hpp"
#include "stick_canvas.hpp"
#include "x_display.hpp"

namespace {

using namespace kinelab_animation;
using kinelab::time_text;

constexpr const char* plugin_name = "render.animation";

class AnimationStage final : public kinelab::Stage {
 public:
  explicit AnimationStage(AnimationSettings settings) : s_(std::move(settings)) {}

  kinelab::Outputs run(const kinelab::Inputs& inputs, kinelab::StageContext& ctx) override {
    const auto points = inputs.one<kinelab::Points3D>("points");
    const auto events = kinelab_draw::merge_event_inputs(inputs);
    const kinelab::BodyModel* model = ctx.model();
    if (!model) throw kinelab::DataError("render.animation needs the config's body model (its stick links)");
    // Every row of the window: an interval of one frame period.
    const kinelab_draw::Sampling sampling =
        kinelab_draw::sample_frames(*points, events.list(), s_.from, s_.to, 1.0 / points->fps, ctx.log());
    const auto layout = kinelab_draw::canvas_layout(s_.width_px, s_.height_px);
    AnimationFigure figure(*points, *model, sampling.frames, events, s_, layout.pane());
    const std::size_t n = sampling.frames.size();
    const double fps = s_.fps.value_or(points->fps);
    kinelab_draw::CanvasText text{
        s_.title.empty() ? kinelab_draw::trial_name(points->meta, ctx.stage_id()) + ": animation, " + s_.view_label
                         : s_.title,
        "", s_.trajectory};
    const std::string what = std::to_string(n) + " frames, " + s_.view_label + ", " + time_text(sampling.from_s) +
                             ".." + time_text(sampling.to_s) + " s; " +
                             kinelab_draw::marked_events_text(
                                 kinelab_draw::events_in_window(events, sampling.from_s, sampling.to_s));

    kinelab_draw::require_x_server(plugin_name);  // before VTK opens a window: without X it aborts the process
    kinelab_draw::StickCanvas canvas(layout, s_.multisamples);
    const auto draw_all = [&](FfmpegPipe* video) {
      for (std::size_t k = 0; k < n; ++k) {
        const Eigen::Index row = sampling.frames[k];
        const std::string stamp = "t = " + kinelab::fixed_text(points->time_s(row), 3) + " s, frame " +
                                  std::to_string(points->first_frame + row);
        text.subtitle = stamp + "   (" + std::to_string(k + 1) + " of " + std::to_string(n) + ")";
        canvas.draw(figure.frame(k), text);
        const kinelab_draw::RgbImage& rgb = canvas.image();
        if (s_.pngs())
          ctx.write_artifact_file(frame_file(s_.folder, k),
                                  "animation frame " + std::to_string(k + 1) + " of " + std::to_string(n) + " (PNG): " +
                                      stamp + "; " + kinelab_draw::marked_events_text(figure.frame_events()),
                                  [&](const std::filesystem::path& temp) { kinelab_draw::write_rgb_png(rgb, temp); });
        if (video) video->write(rgb);
        ctx.progress(static_cast<double>(k + 1) / static_cast<double>(n),
                     "frame " + std::to_string(k + 1) + " of " + std::to_string(n));
        if (ctx.stop_requested())
          throw kinelab::Error("stopped on request after frame " + std::to_string(k + 1) + " of " + std::to_string(n));
      }
    };
    if (s_.mp4()) {
      ctx.write_artifact_file(s_.file, "animation (MP4, " + kinelab::number_text(fps) + " frames/s): " + what,
                              [&](const std::filesystem::path& temp) {
                                FfmpegPipe video(s_.ffmpeg, ffmpeg_mp4_args({s_.width_px, s_.height_px, fps}, temp));
                                draw_all(&video);
                                video.finish();
                              });
    } else {
      draw_all(nullptr);
    }
    ctx.log().info("drew " + what + " into " +
                   (s_.format == Format::both  ? s_.folder + "/ and " + s_.file
                    : s_.format == Format::mp4 ? s_.file
                                               : s_.folder + "/"));
    return {};
  }

  // The followed and traced landmarks must be in the input points.
  kinelab::OutputDescriptions describe(const kinelab::InputDescriptions& inputs) const override {
    kinelab_draw::require_view_landmarks(s_, inputs);
    return {};
  }

 private:
  AnimationSettings s_;
};

class AnimationPlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    static const kinelab::PluginInfo info{
        .name = plugin_name,
        .kind = kinelab::PluginKind::renderer,
        .version = "1.1.0",
        .summary = "Every frame of one view with time stamp and frame number: PNG sequence and/or MP4 (ffmpeg)",
        .doc = "The body model's stick links in every frame from `from` to `to`, one picture a frame, seen from a "
               "viewpoint turned `phi_deg` about Y and `theta_deg` about x (the paper's eqs 1-3) or a fixed "
               "`plane`, with the same view parameters as render.stick. Each picture's subtitle gives the time, "
               "the frame number and its place in the sequence. The zoom is fixed (`zoom_centre` + "
               "`zoom_width_m`), follows the `follow` landmark frame by frame, or by default fits every frame of "
               "the window; `trajectory` paths grow up to the current frame. Every line is projected, zoomed and "
               "clipped to the pane before it is drawn. `format: png` writes `<folder>/frame_00001.png`, ... "
               "(each an artifact written atomically); `mp4` pipes the raw frames to ffmpeg (found on PATH, run "
               "without a shell; H.264, `fps` frames/s, default the trial's rate) and writes `file`; `both` "
               "does both. Without ffmpeg, mp4 and both are refused at validation (install the Debian package "
               "ffmpeg, or use format: png). Drawn offscreen with VTK through X: without a display the host "
               "starts a virtual one (Xvfb). The `events` input takes several event lists (e.g. each foot's "
               "contacts), merged in time order; each frame marks the events of the window up to its time as "
               "render.stick does (a dot at the landmark in the side's colour, name and time), and each "
               "artifact's description lists them.",
        .inputs = {{"points", kinelab::DataKind::points3d, kinelab::Multiplicity::one, "3D landmarks"},
                   {"events", kinelab::DataKind::events, kinelab::Multiplicity::many,
                    "event lists (e.g. each foot's contacts), marked as they happen; their names `from`/`to` may give"}},
        .outputs = {},
        .params = animation_param_specs(),
        .needs_model = true,
        .needs_display = true,  // VTK draws through X: the host provides a display
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params, const kinelab::StageSetup& setup) const override {
    if (!setup.model)
      throw kinelab::Error("render.animation needs a body model (its stick links): set `model:` in the config");
    return std::make_unique<AnimationStage>(parse_animation_settings(params, *setup.model));
  }
};

}  // namespace

KINELAB_PLUGIN(AnimationPlugin)
