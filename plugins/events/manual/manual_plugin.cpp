// events.manual: events at times or frames written in the config.
//   events: {takeoff: 1.25}   times in seconds on the common time base
//   frames: {touchdown: 212}  frame numbers; time = t0 + (frame - first_frame) / fps, with
//                             t0, first_frame and fps of the input (points or series) or,
//                             without an input, t0 = 0, first_frame = 0 and the `fps` param.
#include <algorithm>
#include <cmath>
#include <sstream>

#include <kinelab/kinelab.hpp>

namespace kinelab_events {
namespace {

using kinelab::DataKind;
using kinelab::Multiplicity;
using kinelab::ParamSpec;

struct ManualSettings {
  std::vector<std::pair<std::string, double>> times_s;
  std::vector<std::pair<std::string, std::int64_t>> frames;
  double fps = 0.0;  // 0: not given
};

// The time base frames are counted on.
struct TimeBase {
  double fps = 0.0;
  double t0_s = 0.0;
  std::int64_t first_frame = 0;
  std::string source;
};

class ManualStage final : public kinelab::Stage {
 public:
  explicit ManualStage(ManualSettings s) : s_(std::move(s)) {}

  kinelab::Outputs run(const kinelab::Inputs& inputs, kinelab::StageContext& ctx) override {
    auto events = std::make_shared<kinelab::EventList>();
    for (const auto& [name, t] : s_.times_s) events->events.push_back({name, t, "given in the config (time)"});
    if (!s_.frames.empty()) {
      const TimeBase base = time_base(inputs);
      for (const auto& [name, frame] : s_.frames) {
        const double t = base.t0_s + static_cast<double>(frame - base.first_frame) / base.fps;
        std::ostringstream detail;
        detail << "given in the config (frame " << frame << " at " << kinelab::number_text(base.fps) << " fps, " << base.source << ")";
        events->events.push_back({name, t, detail.str()});
      }
    }
    std::stable_sort(events->events.begin(), events->events.end(),
                     [](const kinelab::Event& a, const kinelab::Event& b) { return a.time_s < b.time_s; });
    ctx.log().info(std::to_string(events->events.size()) + " events from the config");
    for (const kinelab::Event& e : events->events) {
      std::ostringstream line;
      line << e.name << " at " << kinelab::time_text(e.time_s) << " s (" << e.detail << ")";
      ctx.log().info(line.str());
    }
    kinelab::Outputs out;
    out.add("events", std::shared_ptr<const kinelab::EventList>(std::move(events)));
    return out;
  }

 private:
  TimeBase time_base(const kinelab::Inputs& inputs) const {
    TimeBase b;
    if (const auto p = inputs.optional<kinelab::Points3D>("points")) {
      b = {p->fps, p->t0_s, p->first_frame, "time base of the 3D points"};
    } else if (const auto s = inputs.optional<kinelab::SeriesSet>("series")) {
      b = {s->fps, s->t0_s, s->first_frame, "time base of the series"};
    } else {
      if (s_.fps <= 0.0)
        throw kinelab::DataError("events given as frames need a frame rate: set `fps` or connect a stage with "
                                 "points or series under inputs:");
      return {s_.fps, 0.0, 0, "frame 0 at t = 0 s"};
    }
    if (s_.fps > 0.0 && std::abs(s_.fps - b.fps) > 1e-9 * s_.fps) {
      std::ostringstream m;
      m << "param fps " << kinelab::number_text(s_.fps) << " differs from the input's frame rate "
        << kinelab::number_text(b.fps)
        << "; remove fps (the input's is used) or fix it";
      throw kinelab::DataError(m.str());
    }
    if (!(b.fps > 0.0))
      throw kinelab::DataError("the input has no frame rate; set `fps` to convert frames to times");
    return b;
  }

  ManualSettings s_;
};

class ManualPlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    static const kinelab::PluginInfo info{
        .name = "events.manual",
        .kind = kinelab::PluginKind::events,
        .version = "1.0.0",
        .summary = "Events at times or frames given in the config",
        .doc =
            "`events` maps event names to times in seconds; `frames` maps names to frame numbers, converted "
            "with the input's time base, time = t0 + (frame - first_frame) / fps, or, without an input, "
            "time = frame / fps with the `fps` param. At least one of `events` and `frames` is required; the "
            "output is in time order.",
        .inputs = {{"points", DataKind::points3d, Multiplicity::optional, "gives the time base for `frames`"},
                   {"series", DataKind::series, Multiplicity::optional, "gives the time base for `frames`"}},
        .outputs = {{"events", DataKind::events, Multiplicity::one, "the events, in time order"}},
        .params = {ParamSpec::number_map("events", "Event name -> time").unit("s"),
                   ParamSpec::number_map("frames", "Event name -> frame number (whole numbers)").unit("frames"),
                   ParamSpec::number("fps", "Frame rate for `frames` when no input gives one")
                       .unit("frames/s")
                       .min(0.0)},
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params, const kinelab::StageSetup&) const override {
    ManualSettings s;
    if (params.has("events")) s.times_s = params.number_map("events");
    if (params.has("frames"))
      for (const auto& [name, frame] : params.number_map("frames")) {
        if (!std::isfinite(frame) || frame != std::round(frame))
          throw kinelab::ParamError("frames", "frame of '" + name + "' must be a whole number, got " + std::to_string(frame));
        s.frames.emplace_back(name, static_cast<std::int64_t>(frame));
      }
    if (s.times_s.empty() && s.frames.empty())
      throw kinelab::ParamError("events", "give at least one event under `events` (name: time in s) or `frames` "
                                          "(name: frame number)");
    for (const auto& [name, t] : s.times_s)
      if (!std::isfinite(t)) throw kinelab::ParamError("events", "time of '" + name + "' is not a finite number");
    for (const auto& [name, t] : s.times_s)
      for (const auto& [other, f] : s.frames)
        if (name == other)
          throw kinelab::ParamError("frames", "event '" + name + "' is given both as a time and as a frame; keep one");
    if (params.has("fps")) {
      s.fps = params.number("fps");
      if (!(s.fps > 0.0)) throw kinelab::ParamError("fps", "the frame rate must be greater than 0");
    }
    return std::make_unique<ManualStage>(std::move(s));
  }
};

}  // namespace
}  // namespace kinelab_events

KINELAB_PLUGIN(kinelab_events::ManualPlugin)
