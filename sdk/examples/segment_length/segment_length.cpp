// metric.segment_length: an example of a lab's own metric plugin, built out of tree
// against the installed SDK (find_package(kinelab)). It outputs the length of the vector
// from landmark `from` to landmark `to` in every frame, in metres.
#include <cmath>
#include <limits>

#include <kinelab/kinelab.hpp>

namespace {

class SegmentLengthStage final : public kinelab::Stage {
 public:
  SegmentLengthStage(std::string from, std::string to, std::string name)
      : from_(std::move(from)), to_(std::move(to)), name_(std::move(name)) {}

  kinelab::Outputs run(const kinelab::Inputs& inputs, kinelab::StageContext& ctx) override {
    auto points = inputs.one<kinelab::Points3D>("points");
    const auto a = points->landmark_index(from_);
    const auto b = points->landmark_index(to_);
    if (!a || !b)
      throw kinelab::DataError("landmark '" + (!a ? from_ : to_) + "' is not in the 3D points");

    auto out = std::make_shared<kinelab::SeriesSet>();
    out->fps = points->fps;
    out->t0_s = points->t0_s;
    out->first_frame = points->first_frame;
    out->series.push_back({name_, "m", "distance from " + from_ + " to " + to_});
    out->values.resize(points->frames(), 1);
    for (Eigen::Index f = 0; f < points->frames(); ++f)
      out->values(f, 0) = points->has(f, *a) && points->has(f, *b)
                              ? (points->at(f, *b) - points->at(f, *a)).norm()
                              : std::numeric_limits<double>::quiet_NaN();
    ctx.log().info("segment length '" + name_ + "' over " + std::to_string(points->frames()) + " frames");
    kinelab::Outputs outputs;
    outputs.add("series", std::shared_ptr<const kinelab::SeriesSet>(std::move(out)));
    return outputs;
  }

 private:
  std::string from_, to_, name_;
};

class SegmentLengthPlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    static const kinelab::PluginInfo info{
        .name = "metric.segment_length",
        .kind = kinelab::PluginKind::metric,
        .version = "1.0.0",
        .summary = "Distance between two landmarks in every frame (an SDK example)",
        .doc = "The length of the vector from landmark `from` to landmark `to`, in metres.",
        .inputs = {{"points", kinelab::DataKind::points3d, kinelab::Multiplicity::one, "3D landmarks"}},
        .outputs = {{"series", kinelab::DataKind::series, kinelab::Multiplicity::one, "the length series"}},
        .params = {kinelab::ParamSpec::string("from", "Landmark at the start of the segment").required(),
                   kinelab::ParamSpec::string("to", "Landmark at the end of the segment").required(),
                   kinelab::ParamSpec::string("name", "Name of the output series").def("segment_length")},
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params,
                                         const kinelab::StageSetup& setup) const override {
    const auto& from = params.string("from");
    const auto& to = params.string("to");
    if (from == to) throw kinelab::ParamError("to", "'to' must differ from 'from' (both are '" + from + "')");
    if (setup.model)
      for (const auto* lm : {&from, &to})
        if (!setup.model->has_landmark(*lm))
          throw kinelab::ParamError(lm == &from ? "from" : "to",
                                    "landmark '" + *lm + "' is not in body model '" + setup.model->name + "'");
    return std::make_unique<SegmentLengthStage>(from, to, params.string("name"));
  }
};

}  // namespace

KINELAB_PLUGIN(SegmentLengthPlugin)
