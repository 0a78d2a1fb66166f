// Segment names and landmark pairs from configs; landmark columns of Points3D.
#include "kinelab/math/landmark_vector.hpp"

#include <limits>

#include "kinelab/error.hpp"
#include "kinelab/suggest.hpp"

namespace kinelab::math {
namespace {

std::vector<std::string> segment_names(const BodyModel& model) {
  std::vector<std::string> names;
  for (const auto& s : model.segments) names.push_back(s.name);
  return names;
}

}  // namespace

void check_model_landmark(const std::string& landmark, const std::string& param, const BodyModel* model) {
  if (model && !model->has_landmark(landmark))
    throw ParamError(param, "landmark '" + landmark + "' is not in body model '" + model->name + "'" +
                                did_you_mean(landmark, model->landmarks));
}

LandmarkPair parse_landmark_pair(const Value& value, const std::string& param, const BodyModel* model) {
  LandmarkPair pair;
  if (value.is_string()) {
    const std::string& name = value.as_string();
    if (!model)
      throw ParamError(param, "'" + name +
                                  "' looks like a segment name, but the config names no body model (model:); "
                                  "give a landmark pair [from, to] instead or set model:");
    pair.segment = model->find_segment(name);
    if (!pair.segment)
      throw ParamError(param, "segment '" + name + "' is not in body model '" + model->name + "'" +
                                  did_you_mean(name, segment_names(*model)) + "; give one of its segments or a landmark pair [from, to]");
    pair.from = pair.segment->proximal;
    pair.to = pair.segment->distal;
    pair.label = name;
  } else if (value.is_list() && value.as_list().size() == 2 && value.as_list()[0].is_string() &&
             value.as_list()[1].is_string()) {
    pair.from = value.as_list()[0].as_string();
    pair.to = value.as_list()[1].as_string();
    if (pair.from == pair.to)
      throw ParamError(param, "the two landmarks of the pair must differ (both are '" + pair.from + "')");
    pair.label = "[" + pair.from + ", " + pair.to + "]";
  } else {
    throw ParamError(param, "expected a segment name or a landmark pair [from, to], got " + value.to_text());
  }
  check_model_landmark(pair.from, param, model);
  check_model_landmark(pair.to, param, model);
  return pair;
}

std::vector<Eigen::Index> landmark_columns(const Points3D& points, const std::vector<std::string>& names) {
  std::vector<Eigen::Index> columns;
  std::string missing;
  for (const auto& name : names) {
    const auto l = points.landmark_index(name);
    if (!l) {
      if (missing.find("'" + name + "'") == std::string::npos) missing += (missing.empty() ? "'" : ", '") + name + "'";
      columns.push_back(-1);
    } else {
      columns.push_back(*l);
    }
  }
  if (!missing.empty()) {
    std::string have;
    for (const auto& l : points.landmarks) have += (have.empty() ? "" : ", ") + l;
    throw DataError("landmark(s) " + missing + " not in the 3D points (they have: " + have +
                    "); check the names in the config or the body model");
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    bool any = false;
    for (Eigen::Index f = 0; f < points.frames() && !any; ++f) any = points.has(f, columns[i]);
    if (!any)
      throw DataError("landmark '" + names[i] + "' has no position in any of the " +
                      std::to_string(points.frames()) + " frames; nothing can be computed from it");
  }
  return columns;
}

Eigen::Vector3d pair_vector(const Points3D& points, Eigen::Index from, Eigen::Index to, Eigen::Index f) {
  if (!points.has(f, from) || !points.has(f, to)) return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  return points.at(f, to) - points.at(f, from);
}

void require_known_pair(const LandmarkPair& pair, const std::string& param,
                        const std::optional<std::vector<std::string>>& known) {
  for (const auto* landmark : {&pair.from, &pair.to}) require_known_name("landmark", *landmark, known, param);
}

}  // namespace kinelab::math
