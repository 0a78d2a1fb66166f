// metric.euler: Euler angles of a segment in the paper's definition (section 4, eqs 4–19)
// or any intrinsic sequence, with both angular velocities.
#include <cmath>
#include <numbers>

#include <kinelab/kinelab.hpp>
#include <kinelab/math/angle_frames.hpp>
#include <kinelab/math/angle_series.hpp>
#include <kinelab/math/euler.hpp>
#include <kinelab/math/landmark_vector.hpp>
#include <kinelab/math/series_columns.hpp>
#include <kinelab/math/units.hpp>

#include "segment_euler.hpp"

namespace {

namespace km = kinelab::math;

struct EulerConfig {
  km::LandmarkPair segment;   // [proximal, distal]
  km::LandmarkPair adjacent;  // [proximal, distal]
  std::string name;
  bool paper = true;          // sequence: paper (names theta/psi/phi) or an explicit one (_1/_2/_3)
  kinelab_euler::SegmentEulerOptions options;
  std::string mass_centre_source;
};

class EulerStage final : public kinelab::Stage {
 public:
  explicit EulerStage(EulerConfig config) : c_(std::move(config)) {}

  kinelab::Outputs run(const kinelab::Inputs& inputs, kinelab::StageContext& ctx) override {
    auto points = inputs.one<kinelab::Points3D>("points");
    if (!(points->fps > 0.0))
      throw kinelab::DataError("euler '" + c_.name + "': the 3D points have no frame rate (fps = " +
                               std::to_string(points->fps) + "); angular velocities need one");
    const auto col = km::landmark_columns(
        *points, {c_.segment.from, c_.segment.to, c_.adjacent.from, c_.adjacent.to});
    const auto r = kinelab_euler::segment_euler(*points, {col[0], col[1], col[2], col[3]}, c_.options);
    const std::string what = "euler '" + c_.name + "'";
    if (r.present_frames == 0)
      throw kinelab::DataError(what + ": no frame has all the landmarks of segment " + c_.segment.label +
                               " and adjacent " + c_.adjacent.label);
    if (r.undefined_frames == r.present_frames)
      throw kinelab::DataError(what + ": the segment frame is undefined in every frame: segment " +
                               c_.segment.label + " and adjacent " + c_.adjacent.label +
                               " have zero length or are parallel (within singular_threshold_deg) everywhere");
    const std::string summary = km::summarize_status(r.status, points->first_frame);
    if (!summary.empty())
      ctx.log().warn(what + ": " + summary + " (" + std::to_string(r.undefined_frames) +
                     " with an undefined frame: parallel or zero-length segments; " + std::to_string(r.locked_frames) +
                     " in gimbal lock of sequence " + std::string(km::to_string(c_.options.sequence)) + ")");
    ctx.log().info(what + ": segment " + c_.segment.label + ", adjacent " + c_.adjacent.label + ", sequence " +
                   (c_.paper ? std::string("paper (intrinsic XYX)") : std::string(km::to_string(c_.options.sequence))) +
                   ", mass centre " + std::to_string(c_.options.mass_centre_ratio) + " (" + c_.mass_centre_source +
                   "), " + std::to_string(points->frames()) + " frames");

    auto out = std::make_shared<kinelab::SeriesSet>(km::series_on_time_base(*points));
    const std::string seq(km::to_string(c_.options.sequence));
    const std::array<std::string, 3> suffix =
        c_.paper ? std::array<std::string, 3>{"theta", "psi", "phi"} : std::array<std::string, 3>{"1", "2", "3"};
    const std::array<std::string, 3> meaning =
        c_.paper ? std::array<std::string, 3>{"Theta: 1st turn, about lab X", "Psi: 2nd turn, about the turned Y",
                                              "Phi: 3rd turn, about the segment's x"}
                 : std::array<std::string, 3>{std::string("1st turn of ") + seq + ", about " + seq.substr(0, 1),
                                              std::string("2nd turn of ") + seq + ", about " + seq.substr(1, 1),
                                              std::string("3rd turn of ") + seq + ", about " + seq.substr(2, 1)};
    const std::string range = c_.options.unwrap ? " (unwrapped: continuous)" : " (canonical range)";
    for (int k = 0; k < 3; ++k)
      km::append_series(*out, {c_.name + "_" + suffix[static_cast<std::size_t>(k)], "deg",
                               "Euler angle " + meaning[static_cast<std::size_t>(k)] + range},
                        r.angles_rad.col(k) * kinelab::kRadToDeg);
    const std::array<std::string, 3> axis{"x", "y", "z"};
    for (int k = 0; k < 3; ++k)
      km::append_series(*out, {c_.name + "_w" + axis[static_cast<std::size_t>(k)], "deg/s",
                               "angular velocity about the segment's " + axis[static_cast<std::size_t>(k)] +
                                   " axis from the Euler-angle rates (eq. 18)"},
                        r.omega_euler_rad_s.col(k) * kinelab::kRadToDeg);
    for (int k = 0; k < 3; ++k)
      km::append_series(*out, {c_.name + "_w" + axis[static_cast<std::size_t>(k)] + "_r", "deg/s",
                               "angular velocity about the segment's " + axis[static_cast<std::size_t>(k)] +
                                   " axis from the rotation matrices (R^T dR/dt)"},
                        r.omega_matrix_rad_s.col(k) * kinelab::kRadToDeg);
    const std::array<std::string, 3> lab{"X", "Y", "Z"};
    for (int k = 0; k < 3; ++k)
      km::append_series(*out, {c_.name + "_origin_" + lab[static_cast<std::size_t>(k)], "m",
                               "segment frame origin (mass centre), lab " + lab[static_cast<std::size_t>(k)]},
                        r.origin_m.col(k));
    km::append_flag_series(*out, c_.name, r.status);
    kinelab::Outputs outputs;
    outputs.add("series", std::shared_ptr<const kinelab::SeriesSet>(std::move(out)));
    return outputs;
  }

  // The landmarks of `segment` and `adjacent` must be in the input points.
  kinelab::OutputDescriptions describe(const kinelab::InputDescriptions& inputs) const override {
    const auto known = inputs.landmarks("points");
    km::require_known_pair(c_.segment, "segment", known);
    km::require_known_pair(c_.adjacent, "adjacent", known);
    return {};
  }

 private:
  EulerConfig c_;
};

std::vector<std::string> sequence_choices() {
  std::vector<std::string> choices{"paper"};
  for (auto s : km::all_euler_sequences()) choices.emplace_back(km::to_string(s));
  return choices;
}

class EulerPlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    static const kinelab::PluginInfo info{
        .name = "metric.euler",
        .kind = kinelab::PluginKind::metric,
        .version = "1.0.0",
        .summary = "Euler angles and angular velocity of a segment (paper section 4, eqs 4-19)",
        .doc =
            "Segment frame (paper eqs 9-11): origin at the mass centre, y along the long axis from distal to "
            "proximal (the same rule for the adjacent segment), z = y_i x y_(i-1) normalised, x = y x z. "
            "`segment` and `adjacent` are segment names of the body model or landmark pairs "
            "`[proximal, distal]`; without `adjacent` the model's `adjacent` of the segment is used.\n\n"
            "`sequence: paper` (default) turns X by Theta, then the turned Y by Psi, then x by Phi (eqs 4-8, "
            "solved by eqs 15-17 with atan2), i.e. intrinsic XYX; outputs `<name>_theta`, `_psi`, `_phi`. Any "
            "of the 12 intrinsic sequences (XYZ, ZXY, ...; scipy's upper-case convention) gives `<name>_1`, "
            "`_2`, `_3`. With `unwrap: true` the angles are continuous: of the two angle triples of each "
            "rotation the one next to the previous frame is taken and 2*pi multiples are added, so multi-turn "
            "motion stays continuous; with `unwrap: false` they are in the canonical range (first and third "
            "-180..180; second 0..180 for proper Euler, -90..90 for Cardan sequences).\n\n"
            "Frames where the segment frame is undefined (segment and adjacent parallel or of zero length) "
            "or the angles are not unique (gimbal lock: the second angle within `singular_threshold_deg` of "
            "0 or 180 for proper, +-90 for Cardan sequences) are interpolated linearly from the neighbouring "
            "frames, never across missing data, and flagged: `<name>_flag` is 0 measured, 1 interpolated, 2 "
            "no value (NaN: landmarks missing).\n\n"
            "Angular velocity in the segment's own frame (x, y, z), deg/s: `<name>_wx`, `_wy`, `_wz` from the "
            "angle derivatives with the paper's matrix [pi] (eqs 18-19; for another sequence its own [pi]), "
            "and `<name>_wx_r`, `_wy_r`, `_wz_r` from the rotation matrices, omega^ = R^T dR/dt. Derivatives "
            "are central differences (step 1/fps; second-order one-sided at the ends of every run of valid "
            "frames), truncation error h^2/6 |f'''|. Also `<name>_origin_X`, `_Y`, `_Z`: the frame origin "
            "(mass centre), m.",
        .inputs = {{"points", kinelab::DataKind::points3d, kinelab::Multiplicity::one, "3D landmarks"}},
        .outputs = {{"series", kinelab::DataKind::series, kinelab::Multiplicity::one,
                     "angles, angular velocities, origin and flag"}},
        .params =
            {kinelab::ParamSpec::any("segment", "The segment: a segment name or a landmark pair [proximal, distal]")
                 .required(),
             kinelab::ParamSpec::any("adjacent", "The neighbouring segment (eq. 9's y_(i-1)): a segment name or a "
                                                 "landmark pair [proximal, distal]; default: the model's adjacent"),
             kinelab::ParamSpec::string("name", "Prefix of the output series; empty: the segment's name, or "
                                                "'euler' for a landmark pair")
                 .def(""),
             kinelab::ParamSpec::choice("sequence", "Rotation sequence: paper (intrinsic XYX, Theta-Psi-Phi) or an "
                                                    "intrinsic sequence",
                                        sequence_choices())
                 .def("paper"),
             kinelab::ParamSpec::boolean("unwrap", "Continuous angles (true) or the canonical range (false)")
                 .def(true),
             kinelab::ParamSpec::number("mass_centre", "Frame origin: distance of the mass centre from the "
                                                       "proximal end, fraction of the length; default: the "
                                                       "model's, else 0.5")
                 .range(0.0, 1.0),
             kinelab::ParamSpec::number("singular_threshold_deg",
                                        "Segments within this of parallel, or a second angle within this of its "
                                        "singular value, are interpolated and flagged")
                 .unit("deg")
                 .range(0.0, 45.0)
                 .def(0.5)},
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params,
                                         const kinelab::StageSetup& setup) const override {
    EulerConfig c;
    c.segment = km::parse_landmark_pair(params.value("segment"), "segment", setup.model);
    if (params.has("adjacent")) {
      c.adjacent = km::parse_landmark_pair(params.value("adjacent"), "adjacent", setup.model);
    } else if (c.segment.segment && !c.segment.segment->adjacent.empty()) {
      const kinelab::Segment* adj = setup.model->find_segment(c.segment.segment->adjacent);
      if (!adj)
        throw kinelab::ParamError("segment", "segment '" + c.segment.label + "' names adjacent segment '" +
                                                 c.segment.segment->adjacent + "', which is not in body model '" +
                                                 setup.model->name + "'");
      c.adjacent = km::parse_landmark_pair(kinelab::Value(adj->name), "segment", setup.model);
    } else {
      throw kinelab::ParamError("adjacent", "give the adjacent segment (a segment name or [proximal, distal]): " +
                                                std::string(c.segment.segment
                                                                ? "segment '" + c.segment.label +
                                                                      "' has no adjacent in the body model"
                                                                : "the segment is a landmark pair"));
    }
    if (c.segment.from == c.adjacent.from && c.segment.to == c.adjacent.to)
      throw kinelab::ParamError("adjacent", "the adjacent segment must differ from the segment (both are " +
                                                c.segment.label + "): the frame would be undefined in every frame");
    c.name = params.string("name");
    if (c.name.empty()) c.name = c.segment.segment ? c.segment.segment->name : "euler";
    const std::string& sequence = params.string("sequence");
    c.paper = sequence == "paper";
    const auto parsed = c.paper ? std::optional(km::EulerSequence::XYX) : km::parse_euler_sequence(sequence);
    if (!parsed) throw kinelab::ParamError("sequence", "'" + sequence + "' is not 'paper' or one of the 12 sequences");
    c.options.sequence = *parsed;
    c.options.unwrap = params.boolean("unwrap");
    if (params.has("mass_centre")) {
      c.options.mass_centre_ratio = params.number("mass_centre");
      c.mass_centre_source = "parameter";
    } else if (c.segment.segment && c.segment.segment->mass_centre) {
      c.options.mass_centre_ratio = *c.segment.segment->mass_centre;
      c.mass_centre_source = "body model";
    } else {
      c.options.mass_centre_ratio = 0.5;
      c.mass_centre_source = "default";
    }
    c.options.singular_threshold_rad = params.number("singular_threshold_deg") * std::numbers::pi / 180.0;
    return std::make_unique<EulerStage>(std::move(c));
  }
};

}  // namespace

KINELAB_PLUGIN(EulerPlugin)
