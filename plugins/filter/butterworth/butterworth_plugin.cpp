// filter.butterworth: the declaration (ports, parameters) and the factory of the stage.
#include <kinelab/kinelab.hpp>

#include "butterworth_stage.hpp"

namespace kinelab_filter {
namespace {

using kinelab::DataKind;
using kinelab::Multiplicity;
using kinelab::ParamSpec;

class ButterworthPlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    static const kinelab::PluginInfo info{
        .name = "filter.butterworth",
        .kind = kinelab::PluginKind::conditioning,
        .version = "1.0.0",
        .summary = "Zero-lag (forward-backward) low-pass Butterworth filter, fixed cutoff or Winter's residual analysis",
        .doc =
            "Low-pass filters every landmark trajectory (X, Y, Z) and/or every series with a digital Butterworth "
            "filter run forwards and backwards (no phase lag). `order` is the total order of the zero-lag filter "
            "(two passes of order/2). Each pass is designed by the bilinear transform with pre-warping at a "
            "corrected cutoff, tan(pi f_p/fs) = tan(pi f_c/fs) / C with Winter's C = (2^(1/2) - 1)^(1/order), "
            "so that the zero-lag filter is exactly -3 dB at `cutoff_hz`. Runs are padded at both ends by odd "
            "reflection of 3 (order/2 + 1) samples (as scipy.signal.filtfilt). Missing samples split a "
            "trajectory into runs that are filtered separately, never across a gap, and stay missing. "
            "`cutoff: auto` chooses the cutoff per landmark (X, Y, Z together) or per series by Winter's "
            "residual analysis, logs it and writes `<stage>_cutoffs.csv`. See docs/filtering.md.",
        .inputs = {{"points", DataKind::points3d, Multiplicity::optional, "3D landmark trajectories to filter"},
                   {"series", DataKind::series, Multiplicity::optional, "series to filter"}},
        .outputs = {{"points", DataKind::points3d, Multiplicity::optional, "the filtered trajectories"},
                    {"series", DataKind::series, Multiplicity::optional, "the filtered series"}},
        .params =
            {ParamSpec::integer("order", "Total order of the zero-lag filter (both passes together); even, >= 2")
                 .range(2, 20)
                 .def(4),
             ParamSpec::number("cutoff_hz",
                               "Cutoff where the zero-lag filter is -3 dB (|H|^2 = 1/2); > 0 and below fps/2 "
                               "(checked at run). Used when cutoff is fixed")
                 .unit("Hz")
                 .min(0.0)
                 .def(6.0),
             ParamSpec::choice("cutoff",
                               "fixed: use cutoff_hz; auto: choose it per landmark/series by Winter's residual "
                               "analysis (logged and written to <stage>_cutoffs.csv)",
                               {"fixed", "auto"})
                 .def("fixed"),
             ParamSpec::number_list("auto_tail",
                                    "Residual analysis: the noise tail the line is fitted to, [from, to] as "
                                    "fractions of the Nyquist frequency")
                 .range(0.0, 1.0)
                 .def(kinelab::Value::List{kinelab::Value(0.3), kinelab::Value(0.7)}),
             ParamSpec::string_list("series_names",
                                    "Series to filter (default: all); the others pass through unchanged")
                 .def(kinelab::Value::List{})},
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params, const kinelab::StageSetup&) const override {
    ButterworthSettings s;
    const std::int64_t order = params.integer("order");
    if (order % 2 != 0)
      throw kinelab::ParamError("order", "the total order must be even (it is split over the forward and the "
                                         "backward pass), got " + std::to_string(order));
    s.total_order = static_cast<int>(order);
    s.cutoff_hz = params.number("cutoff_hz");
    if (!(s.cutoff_hz > 0.0))
      throw kinelab::ParamError("cutoff_hz", "the cutoff must be greater than 0 Hz, got " + kinelab::number_text(s.cutoff_hz));
    s.mode = params.string("cutoff") == "auto" ? CutoffMode::automatic : CutoffMode::fixed;
    const std::vector<double> tail = params.number_list("auto_tail");
    if (tail.size() != 2 || !(tail[0] > 0.0 && tail[0] < tail[1] && tail[1] < 1.0))
      throw kinelab::ParamError("auto_tail", "give two fractions of the Nyquist frequency, 0 < from < to < 1, "
                                             "e.g. [0.3, 0.7]");
    s.auto_options.total_order = s.total_order;
    s.auto_options.tail_from = tail[0];
    s.auto_options.tail_to = tail[1];
    s.series_names = params.string_list("series_names");
    return std::make_unique<ButterworthStage>(std::move(s));
  }
};

}  // namespace
}  // namespace kinelab_filter

KINELAB_PLUGIN(kinelab_filter::ButterworthPlugin)
