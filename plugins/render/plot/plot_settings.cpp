#include "plot_settings.hpp"

#include <cmath>

#include <kinelab/error.hpp>
#include <kinelab/value.hpp>

#include "picture_params.hpp"

namespace kinelab_plot {

using kinelab::ParamError;
using kinelab::ParamSpec;
using kinelab::Value;

std::vector<ParamSpec> plot_param_specs() {
  return {
      ParamSpec::string_list("series", "Names of the series to plot against time (several per plot)").required(),
      ParamSpec::string("title", "Title; default: the trial (series meta trial or source_file, else the stage id) and the series").def(""),
      ParamSpec::string("x_label", "Title of the time axis").def("time (s)"),
      ParamSpec::string("y_label", "Title of the value axis; default: the series' names with their units").def(""),
      ParamSpec::any("from", "Start of the plotted window: a time in s, or an event with an optional offset "
                             "(takeoff-0.1, touchdown before takeoff: docs/config.md#event-times; needs the events "
                             "input); default the first sample")
          .unit("s"),
      ParamSpec::any("to", "End of the window, as `from`; default the last sample").unit("s"),
      ParamSpec::number_list("y_range", "Fixed value axis [low, high] (e.g. the paper's degree range); "
                                        "default: fit the data"),
      ParamSpec::string_list("events", "Names of the events marked as labelled vertical lines; default: every "
                                       "event of the events input in the window"),
      ParamSpec::number_list("size", "Image size [width, height]").unit("px").range(200, 8000)
          .def(Value(Value::List{Value(1200), Value(700)})),
      ParamSpec::string("file", "PNG artifact name (ends in .png)").def("plot.png"),
      ParamSpec::boolean("svg", "Also write the plot as vector SVG, <file stem>.svg").def(false),
      ParamSpec::boolean("pdf", "Also write the plot as vector PDF, <file stem>.pdf (the SVG's content: lines and text stay vectors)").def(false),
  };
}

PlotSettings parse_plot_settings(const kinelab::Params& params) {
  PlotSettings s;
  s.series = params.string_list("series");
  if (s.series.empty()) throw ParamError("series", "name at least one series to plot");
  s.title = params.string("title");
  s.x_label = params.string("x_label");
  s.y_label = params.string("y_label");
  s.from = kinelab_draw::parse_time_bound(params, "from");
  s.to = kinelab_draw::parse_time_bound(params, "to");
  if (s.from.time_s && s.to.time_s && !(*s.from.time_s < *s.to.time_s))
    throw ParamError("from", "from (" + s.from.text("") + ") must be before to (" + s.to.text("") + ")");
  if (params.has("y_range")) {
    const auto r = params.number_list("y_range");
    if (r.size() != 2 || !(r[0] < r[1]) || !std::isfinite(r[0]) || !std::isfinite(r[1]))
      throw ParamError("y_range", "expected [low, high] with low < high, e.g. [90, 180]");
    s.y_range = std::make_pair(r[0], r[1]);
  }
  if (params.has("events")) s.events = params.string_list("events");
  const auto size = kinelab_draw::parse_image_size(params);
  s.width_px = size.width_px;
  s.height_px = size.height_px;
  s.file = kinelab_draw::parse_png_file(params);
  s.svg = params.boolean("svg");
  s.pdf = params.boolean("pdf");
  return s;
}

}  // namespace kinelab_plot
