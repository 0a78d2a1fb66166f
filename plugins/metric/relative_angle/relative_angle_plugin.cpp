// metric.relative_angle: the angle between two vectors, 0..180 deg (paper eqs 28–30).
#include <kinelab/kinelab.hpp>
#include <kinelab/math/angle_frames.hpp>
#include <kinelab/math/landmark_vector.hpp>
#include <kinelab/math/series_columns.hpp>
#include <kinelab/math/vector_angles.hpp>

namespace {

namespace km = kinelab::math;

class RelativeAngleStage final : public kinelab::Stage {
 public:
  RelativeAngleStage(km::LandmarkPair a, km::LandmarkPair b, std::string name)
      : a_(std::move(a)), b_(std::move(b)), name_(std::move(name)) {}

  kinelab::Outputs run(const kinelab::Inputs& inputs, kinelab::StageContext& ctx) override {
    auto points = inputs.one<kinelab::Points3D>("points");
    const auto col = km::landmark_columns(*points, {a_.from, a_.to, b_.from, b_.to});
    auto out = std::make_shared<kinelab::SeriesSet>(km::series_on_time_base(*points));
    const km::AngleMessages messages{
        .what = "relative angle '" + name_ + "'",
        .no_data = "no frame has all of the landmarks of a = " + a_.label + " and b = " + b_.label,
        .all_undefined =
            "a = " + a_.label + " or b = " + b_.label + " has zero length in every frame; the angle is undefined",
        .undefined_note = "",
        .info = " between " + a_.label + " and " + b_.label + " over " + std::to_string(points->frames()) + " frames"};
    km::append_angle_series(*out, {name_, "deg", "angle between " + a_.label + " and " + b_.label + ", 0..180"},
                            messages, ctx.log(), [&](Eigen::Index f) -> km::FrameAngle {
                              const Eigen::Vector3d a = km::pair_vector(*points, col[0], col[1], f);
                              const Eigen::Vector3d b = km::pair_vector(*points, col[2], col[3], f);
                              if (!a.allFinite() || !b.allFinite()) return km::FrameAngle::no_data();
                              return km::relative_angle_rad(a, b);  // eqs 28–30
                            });
    kinelab::Outputs outputs;
    outputs.add("series", std::shared_ptr<const kinelab::SeriesSet>(std::move(out)));
    return outputs;
  }

  // The landmarks of `a` and `b` must be in the input points.
  kinelab::OutputDescriptions describe(const kinelab::InputDescriptions& inputs) const override {
    const auto known = inputs.landmarks("points");
    km::require_known_pair(a_, "a", known);
    km::require_known_pair(b_, "b", known);
    kinelab::OutputDescriptions out;
    out.add("series", km::angle_series_description(name_));
    return out;
  }

 private:
  km::LandmarkPair a_, b_;
  std::string name_;
};

class RelativeAnglePlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    static const kinelab::PluginInfo info{
        .name = "metric.relative_angle",
        .kind = kinelab::PluginKind::metric,
        .version = "1.0.0",
        .summary = "Angle between two vectors, 0..180 deg (paper eqs 28-30)",
        .doc = "The angle between vector `a` and vector `b` in every frame, 0..180 deg, computed as "
               "atan2(|a x b|, a . b) (the paper's eqs 28-30, accurate near 0 and 180). `a` and `b` are each a "
               "segment name of the body model (the vector from its proximal to its distal landmark) or a "
               "landmark pair `[from, to]` (the vector from `from` to `to`). The knee angle of the paper's "
               "Fig. 11 is `a: [right_knee, right_hip]`, `b: [right_knee, right_ankle]` (a straight leg is "
               "about 180 deg). Outputs `<name>` (deg) and `<name>_flag` (0 measured, 2 no value: a landmark "
               "missing or a vector of zero length in that frame).",
        .inputs = {{"points", kinelab::DataKind::points3d, kinelab::Multiplicity::one, "3D landmarks"}},
        .outputs = {{"series", kinelab::DataKind::series, kinelab::Multiplicity::one, "`<name>` and `<name>_flag`"}},
        .params = {kinelab::ParamSpec::any("a", "First vector: a segment name or a landmark pair [from, to]").required(),
                   kinelab::ParamSpec::any("b", "Second vector: a segment name or a landmark pair [from, to]").required(),
                   kinelab::ParamSpec::string("name", "Name of the output series").def("relative_angle")},
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params,
                                         const kinelab::StageSetup& setup) const override {
    auto a = km::parse_landmark_pair(params.value("a"), "a", setup.model);
    auto b = km::parse_landmark_pair(params.value("b"), "b", setup.model);
    const std::string& name = params.string("name");
    if (name.empty()) throw kinelab::ParamError("name", "the series name must not be empty");
    return std::make_unique<RelativeAngleStage>(std::move(a), std::move(b), name);
  }
};

}  // namespace

KINELAB_PLUGIN(RelativeAnglePlugin)
