// metric.segment_length: an example of a lab's own metric plugin, built out of tree
// against the installed SDK (find_package(kinelab)). It outputs the length of the vector
// from landmark `from` to landmark `to` in every frame, in metres (NaN where either is
// missing). Its test, through the testing kit (kinelab/testing.hpp), is
// tests/testing/segment_length_example_test.cpp; docs/writing-a-plugin.md walks through both.
#include <kinelab/kinelab.hpp>
#include <kinelab/math/landmark_vector.hpp>
#include <kinelab/math/series_columns.hpp>

namespace {

namespace km = kinelab::math;

class SegmentLengthStage final : public kinelab::Stage {
 public:
  SegmentLengthStage(std::string from, std::string to, std::string name)
      : from_(std::move(from)), to_(std::move(to)), name_(std::move(name)) {}

  kinelab::Outputs run(const kinelab::Inputs& inputs, kinelab::StageContext& ctx) override {
    auto points = inputs.one<kinelab::Points3D>("points");
    // Throws DataError naming a landmark the points lack (or never have).
    const auto col = km::landmark_columns(*points, {from_, to_});
    Eigen::VectorXd length_m(points->frames());
    for (Eigen::Index f = 0; f < points->frames(); ++f)
      length_m[f] = km::pair_vector(*points, col[0], col[1], f).norm();  // NaN where one is missing
    auto out = std::make_shared<kinelab::SeriesSet>(km::series_on_time_base(*points));
    km::append_series(*out, {name_, "m", "distance from " + from_ + " to " + to_}, length_m);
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
    km::check_model_landmark(from, "from", setup.model);  // only when the config names a model
    km::check_model_landmark(to, "to", setup.model);
    return std::make_unique<SegmentLengthStage>(from, to, params.string("name"));
  }
};

}  // namespace

KINELAB_PLUGIN(SegmentLengthPlugin)
