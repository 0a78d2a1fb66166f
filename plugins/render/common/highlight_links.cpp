#include "highlight_links.hpp"

#include <kinelab/error.hpp>
#include <kinelab/suggest.hpp>
#include <kinelab/value.hpp>

namespace kinelab_draw {

using kinelab::ParamError;
using kinelab::Value;

kinelab::ParamSpec highlight_param_spec() {
  return kinelab::ParamSpec::any("highlight",
                                 "Links drawn thicker in cyan (#00c0c0) with a legend entry, each named by its "
                                 "two landmarks (either order): [[left_hip, left_knee], [left_knee, left_ankle]]")
      .def(Value(Value::List{}));
}

namespace {

const char* kShape = "expected a list of [landmark, landmark] pairs, e.g. [[left_hip, left_knee]]";

std::string link_text(const std::string& a, const std::string& b) { return a + "-" + b; }

}  // namespace

std::vector<LinkName> parse_highlight(const kinelab::Params& params, const kinelab::BodyModel& model) {
  std::vector<LinkName> out;
  if (!params.has("highlight")) return out;
  const Value& v = params.value("highlight");
  if (v.is_null()) return out;
  if (!v.is_list()) throw ParamError("highlight", kShape);
  std::vector<std::string> links;  // the model's links as "from-to", for the did-you-mean
  for (const auto& l : model.links) links.push_back(link_text(l.from, l.to));
  for (const Value& pair : v.as_list()) {
    if (!pair.is_list() || pair.as_list().size() != 2 || !pair.as_list()[0].is_string() ||
        !pair.as_list()[1].is_string())
      throw ParamError("highlight", kShape);
    const std::string a = pair.as_list()[0].as_string(), b = pair.as_list()[1].as_string();
    for (const auto& name : {a, b})
      if (!model.has_landmark(name))
        throw ParamError("highlight", "landmark '" + name + "' is not in body model '" + model.name + "'" +
                                          kinelab::did_you_mean(name, model.landmarks));
    bool found = false;
    for (const auto& l : model.links) found = found || (l.from == a && l.to == b) || (l.from == b && l.to == a);
    if (!found)
      throw ParamError("highlight", "no link " + link_text(a, b) + " in body model '" + model.name + "'" +
                                        kinelab::did_you_mean(link_text(a, b), links));
    out.emplace_back(a, b);
  }
  return out;
}

void mark_highlighted(const kinelab::Points3D& points, const std::vector<LinkName>& highlight,
                      std::vector<ColumnLink>& links) {
  for (const auto& [a, b] : highlight) {
    const auto ca = points.landmark_index(a), cb = points.landmark_index(b);
    if (!ca || !cb) continue;  // the points lack a landmark: nothing of that link is drawn
    for (auto& l : links)
      if ((l.from == *ca && l.to == *cb) || (l.from == *cb && l.to == *ca)) l.highlighted = true;
  }
}

std::vector<std::string> highlight_names(const std::vector<LinkName>& highlight) {
  std::vector<std::string> out;
  for (const auto& [a, b] : highlight) out.push_back(a + "\u2013" + b);
  return out;
}

}  // namespace kinelab_draw
