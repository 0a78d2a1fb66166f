// metric.projected_angle: the angle of b against a seen from view (the paper's r3), -180..180 deg
// (eqs 21–27).
#include <kinelab/kinelab.hpp>
#include <kinelab/math/angle_frames.hpp>
#include <kinelab/math/landmark_vector.hpp>
#include <kinelab/math/series_columns.hpp>
#include <kinelab/math/vector_angles.hpp>

#include "view_direction.hpp"

namespace {

namespace km = kinelab::math;
using kinelab_projected_angle::ViewDirection;

class ProjectedAngleStage final : public kinelab::Stage {
 public:
  ProjectedAngleStage(km::LandmarkPair a, km::LandmarkPair b, ViewDirection view, std::string name)
      : a_(std::move(a)), b_(std::move(b)), view_(std::move(view)), name_(std::move(name)) {}

  kinelab::Outputs run(const kinelab::Inputs& inputs, kinelab::StageContext& ctx) override {
    auto points = inputs.one<kinelab::Points3D>("points");
    std::vector<std::string> names{a_.from, a_.to, b_.from, b_.to};
    if (view_.pair) {
      names.push_back(view_.pair->from);
      names.push_back(view_.pair->to);
    }
    const auto col = km::landmark_columns(*points, names);
    auto out = std::make_shared<kinelab::SeriesSet>(km::series_on_time_base(*points));
    const km::AngleMessages messages{
        .what = "projected angle '" + name_ + "'",
        .no_data =
            "no frame has all the landmarks of a = " + a_.label + ", b = " + b_.label + " and view = " + view_.label,
        .all_undefined = "undefined in every frame (a zero vector, or a = " + a_.label + " or b = " + b_.label +
                         " parallel to view = " + view_.label + ")",
        .undefined_note = "a zero vector or a or b along view",
        .info = " of " + b_.label + " against " + a_.label + " seen from " + view_.label + " over " +
                std::to_string(points->frames()) + " frames"};
    km::append_angle_series(*out,
                            {name_, "deg",
                             "angle of " + b_.label + " against " + a_.label + " seen from " + view_.label +
                                 ", -180..180, counter-clockwise positive as seen from the view"},
                            messages, ctx.log(), [&](Eigen::Index f) -> km::FrameAngle {
                              const Eigen::Vector3d a = km::pair_vector(*points, col[0], col[1], f);
                              const Eigen::Vector3d b = km::pair_vector(*points, col[2], col[3], f);
                              const Eigen::Vector3d view =
                                  view_.fixed ? *view_.fixed : km::pair_vector(*points, col[4], col[5], f);
                              if (!a.allFinite() || !b.allFinite() || !view.allFinite())
                                return km::FrameAngle::no_data();
                              return km::projected_angle_rad(a, b, view);  // eqs 21–27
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
  ViewDirection view_;
  std::string name_;
};

class ProjectedAnglePlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    static const kinelab::PluginInfo info{
        .name = "metric.projected_angle",
        .kind = kinelab::PluginKind::metric,
        .version = "1.0.0",
        .summary = "Angle of b against a seen from a view direction, -180..180 deg (paper eqs 21-27)",
        .doc = "The angle of `b` against `a` seen from `view` (the paper's r2 against r1 seen from r3, eqs 21-27): "
               "both vectors are projected on the plane perpendicular to `view` and the angle from `a`'s "
               "projection to `b`'s is measured, -180..180 deg, positive when it turns counter-clockwise as "
               "seen by an eye at the tip of `view` looking back towards its start (the right-hand rule about "
               "`view`; looking the other way, along `view`, the positive sense appears clockwise). Example: "
               "a = +X, b = +Y, view = Z gives +90, view = -Z gives -90. `a` and `b` "
               "are segment names (proximal to distal) or landmark pairs `[from, to]`; `view` is a lab axis "
               "`X`, `Y`, `Z` (or `-X`, `-Y`, `-Z`), a fixed vector `[x, y, z]`, a landmark pair or a segment "
               "name. Outputs `<name>` (deg) and `<name>_flag` (0 measured, 2 no value: a landmark missing, a "
               "zero vector, or a or b along the view in that frame).",
        .inputs = {{"points", kinelab::DataKind::points3d, kinelab::Multiplicity::one, "3D landmarks"}},
        .outputs = {{"series", kinelab::DataKind::series, kinelab::Multiplicity::one, "`<name>` and `<name>_flag`"}},
        .params = {kinelab::ParamSpec::any("a", "Reference vector: a segment name or a landmark pair [from, to]")
                       .required(),
                   kinelab::ParamSpec::any("b", "Measured vector: a segment name or a landmark pair [from, to]")
                       .required(),
                   kinelab::ParamSpec::any("view", "Direction the angle is seen from (the paper's r3): the angle "
                                                   "is counter-clockwise positive as seen from the tip of this "
                                                   "vector looking back at its start. X, Y, Z, -X, -Y, -Z, "
                                                   "[x, y, z], a landmark pair [from, to] or a segment name")
                       .required(),
                   kinelab::ParamSpec::string("name", "Name of the output series").def("projected_angle")},
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params,
                                         const kinelab::StageSetup& setup) const override {
    auto a = km::parse_landmark_pair(params.value("a"), "a", setup.model);
    auto b = km::parse_landmark_pair(params.value("b"), "b", setup.model);
    auto view = kinelab_projected_angle::parse_view(params.value("view"), setup.model);
    const std::string& name = params.string("name");
    if (name.empty()) throw kinelab::ParamError("name", "the series name must not be empty");
    return std::make_unique<ProjectedAngleStage>(std::move(a), std::move(b), std::move(view), name);
  }
};

}  // namespace

KINELAB_PLUGIN(ProjectedAnglePlugin)
