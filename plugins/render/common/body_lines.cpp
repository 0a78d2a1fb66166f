#include "body_lines.hpp"

#include <array>
#include <string>

#include <kinelab/error.hpp>

namespace kinelab_draw {

namespace {
bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }
}  // namespace

Side side_of(const kinelab::StickLink& link) {
  if (starts_with(link.from, "left_") && starts_with(link.to, "left_")) return Side::left;
  if (starts_with(link.from, "right_") && starts_with(link.to, "right_")) return Side::right;
  return Side::centre;
}

Side side_of_landmark(const std::string& landmark) {
  if (starts_with(landmark, "left_")) return Side::left;
  if (starts_with(landmark, "right_")) return Side::right;
  return Side::centre;
}

const char* side_colour(Side side) {
  switch (side) {
    case Side::left: return "#1f77b4";   // blue
    case Side::right: return "#d62728";  // red
    default: return "#7f7f7f";           // grey
  }
}

const char* side_tint(Side side) {
  switch (side) {
    case Side::left: return "#8fbbd9";   // side_colour(left) halfway to white
    case Side::right: return "#ea9393";  // side_colour(right) halfway to white
    default: return "#4d4d4d";
  }
}

const char* highlight_colour() { return "#00c0c0"; }

const char* trajectory_colour(std::size_t k) {
  static constexpr std::array<const char*, 5> colours{"#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2"};
  return colours[k % colours.size()];
}

std::vector<ColumnLink> link_columns(const kinelab::Points3D& points, const kinelab::BodyModel& model) {
  std::vector<ColumnLink> out;
  for (const auto& link : model.links) {
    const auto a = points.landmark_index(link.from), b = points.landmark_index(link.to);
    if (a && b) out.push_back({*a, *b, side_of(link)});
  }
  if (out.empty()) throw kinelab::DataError("the points have none of the landmarks of body model '" + model.name + "'s links");
  return out;
}

void append_frame_lines(const kinelab::Points3D& points, const std::vector<ColumnLink>& links, Eigen::Index frame,
                        const kinelab::render::Viewport& viewport, std::vector<FigureLine>& out) {
  for (const auto& link : links)
    if (const auto s = viewport.line(points.at(frame, link.from), points.at(frame, link.to)))
      out.push_back({*s, link.side, link.highlighted});
}

}  // namespace kinelab_draw
