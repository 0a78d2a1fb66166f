// metric.plane_angle: a segment's angle projected on a fixed lab plane against a lab axis
// (paper section 5: 静止座標系の各平面に投影したときの指定された軸となす角), -180..180 deg.
#include <cmath>
#include <numbers>

#include <kinelab/kinelab.hpp>
#include <kinelab/math/angle_frames.hpp>
#include <kinelab/math/landmark_vector.hpp>
#include <kinelab/math/rotation.hpp>
#include <kinelab/math/series_columns.hpp>
#include <kinelab/math/vector_angles.hpp>

namespace {

namespace km = kinelab::math;

class PlaneAngleStage final : public kinelab::Stage {
 public:
  PlaneAngleStage(km::LandmarkPair segment, km::Plane plane, Eigen::Vector3d reference, std::string axis_label,
                  std::string name)
      : segment_(std::move(segment)), plane_(plane), reference_(reference), axis_label_(std::move(axis_label)),
        name_(std::move(name)) {}

  kinelab::Outputs run(const kinelab::Inputs& inputs, kinelab::StageContext& ctx) override {
    auto points = inputs.one<kinelab::Points3D>("points");
    const auto col = km::landmark_columns(*points, {segment_.from, segment_.to});
    auto out = std::make_shared<kinelab::SeriesSet>(km::series_on_time_base(*points));
    const std::string plane(km::to_string(plane_));
    const km::AngleMessages messages{
        .what = "plane angle '" + name_ + "'",
        .no_data = "no frame has both landmarks of " + segment_.label,
        .all_undefined = segment_.label + " has zero length or is perpendicular to plane " + plane +
                         " in every frame where its landmarks are present; the angle is undefined",
        .undefined_note = "zero length or perpendicular to the plane",
        .info = " of " + segment_.label + " in plane " + plane + " against " + axis_label_ + " over " +
                std::to_string(points->frames()) + " frames"};
    km::append_angle_series(*out,
                            {name_, "deg",
                             "angle of " + segment_.label + " projected on plane " + plane + " against " + axis_label_ +
                                 ", -180..180, positive from " + plane.substr(0, 1) + " towards " + plane.substr(1, 1)},
                            messages, ctx.log(), [&](Eigen::Index f) -> km::FrameAngle {
                              const Eigen::Vector3d s = km::pair_vector(*points, col[0], col[1], f);
                              if (!s.allFinite()) return km::FrameAngle::no_data();
                              return km::plane_angle_rad(s, plane_, reference_);
                            });
    kinelab::Outputs outputs;
    outputs.add("series", std::shared_ptr<const kinelab::SeriesSet>(std::move(out)));
    return outputs;
  }

  // The landmarks of `segment` must be in the input points.
  kinelab::OutputDescriptions describe(const kinelab::InputDescriptions& inputs) const override {
    const auto known = inputs.landmarks("points");
    km::require_known_pair(segment_, "segment", known);
    kinelab::OutputDescriptions out;
    out.add("series", km::angle_series_description(name_));
    return out;
  }

 private:
  km::LandmarkPair segment_;
  km::Plane plane_;
  Eigen::Vector3d reference_;
  std::string axis_label_;
  std::string name_;
};

class PlaneAnglePlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    static const kinelab::PluginInfo info{
        .name = "metric.plane_angle",
        .kind = kinelab::PluginKind::metric,
        .version = "1.0.0",
        .summary = "Segment angle projected on a lab plane against a lab axis, -180..180 deg",
        .doc = "The segment (a segment name: proximal to distal, or a landmark pair `[from, to]`) is projected "
               "on the lab plane `plane` and its angle against lab axis `axis` (which must lie in that plane) "
               "is measured, -180..180 deg. The plane's name gives the positive sense: turning from its first "
               "axis towards its second, i.e. counter-clockwise about first x second (XY: +Z, YZ: +X, ZX: +Y; "
               "the reversed names YX, ZY, XZ turn the other way). Example: the thigh's angle to the vertical "
               "in the sagittal plane, `segment: right_thigh, plane: XY, axis: -Y`. Outputs `<name>` (deg) and "
               "`<name>_flag` (0 measured, 2 no value: a landmark missing, or the segment of zero length or "
               "perpendicular to the plane in that frame). Computed by the paper's eqs 21-27 with the plane's "
               "normal as the view.",
        .inputs = {{"points", kinelab::DataKind::points3d, kinelab::Multiplicity::one, "3D landmarks"}},
        .outputs = {{"series", kinelab::DataKind::series, kinelab::Multiplicity::one, "`<name>` and `<name>_flag`"}},
        .params = {kinelab::ParamSpec::any("segment", "The segment: a segment name or a landmark pair [from, to]")
                       .required(),
                   kinelab::ParamSpec::choice("plane", "Lab plane projected on; the order of the letters gives "
                                                       "the positive sense",
                                              {"XY", "YZ", "ZX", "YX", "ZY", "XZ"})
                       .required(),
                   kinelab::ParamSpec::choice("axis", "Lab axis in the plane the angle is measured from",
                                              {"X", "Y", "Z", "-X", "-Y", "-Z"})
                       .required(),
                   kinelab::ParamSpec::string("name", "Name of the output series").def("plane_angle")},
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params,
                                         const kinelab::StageSetup& setup) const override {
    auto segment = km::parse_landmark_pair(params.value("segment"), "segment", setup.model);
    const auto plane = km::parse_plane(params.string("plane"));
    if (!plane) throw kinelab::ParamError("plane", "'" + params.string("plane") + "' is not XY, YZ, ZX, YX, ZY or XZ");
    std::string axis_text = params.string("axis");
    const bool negative = !axis_text.empty() && axis_text.front() == '-';
    const auto axis = km::parse_axis(negative ? axis_text.substr(1) : axis_text);
    if (!axis) throw kinelab::ParamError("axis", "'" + axis_text + "' is not X, Y, Z, -X, -Y or -Z");
    if (!km::plane_contains(*plane, *axis))
      throw kinelab::ParamError("axis", "axis " + axis_text + " does not lie in plane " + params.string("plane") +
                                            "; use one of the plane's two axes");
    const std::string& name = params.string("name");
    if (name.empty()) throw kinelab::ParamError("name", "the series name must not be empty");
    return std::make_unique<PlaneAngleStage>(std::move(segment), *plane,
                                             (negative ? -1.0 : 1.0) * km::unit_vector(*axis), axis_text, name);
  }
};

}  // namespace

KINELAB_PLUGIN(PlaneAnglePlugin)
