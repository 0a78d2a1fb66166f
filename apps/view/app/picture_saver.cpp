#include "picture_saver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <kinelab/data.hpp>
#include <kinelab/error.hpp>

namespace kinelab_view {

namespace {

using kinelab::Value;

Value point(const Eigen::Vector3d& p) { return Value(Value::List{Value(p.x()), Value(p.y()), Value(p.z())}); }

// Rounded to 1e-9°: the view keeps radians, and -30° through radians and back is
// -29.999999999999996°, which the picture's pane title would print.
double degrees(double rad) { return std::round(rad * 180.0 / 3.14159265358979323846 * 1e9) / 1e9; }

}  // namespace

std::pair<std::string, ParamValues> picture_params(const Scene& scene, const SavedView& saved) {
  if (!scene.model) throw kinelab::Error("saving a picture needs a body model (its stick links): give --model");
  const double t = scene.points.time_s(saved.frame);
  Value::List trajectory, highlight;
  if (saved.trajectories)  // the panes trace every landmark; the renderers take the model's
    for (const auto& l : scene.points.landmarks)
      if (scene.model->has_landmark(l)) trajectory.emplace_back(l);
  for (const auto& [a, b] : saved.highlight) highlight.emplace_back(Value::List{Value(a), Value(b)});
  ParamValues params{
      {"phi_deg", Value(degrees(saved.view.phi_rad))},
      {"theta_deg", Value(degrees(saved.view.theta_rad))},
      {"trajectory", Value(trajectory)},
      {"highlight", Value(highlight)},
      {"title", Value(scene.title + " \u2014 frame " + std::to_string(scene.points.first_frame + saved.frame))},
  };
  if (saved.four_panes) {
    Value::List centres;
    double width_m = 0;
    for (const auto& z : saved.pane_zooms) {
      centres.push_back(point(z.centre_m));
      width_m = std::max(width_m, z.width_m);
    }
    params.insert(params.end(), {{"at", Value(t)},
                                 {"zoom_centres", Value(centres)},
                                 {"width_m", Value(width_m)},
                                 {"size", Value(Value::List{Value(std::max(400, saved.width_px)),
                                                            Value(std::max(400, saved.height_px))})}});
    return {"render.four_pane", params};
  }
  params.insert(params.end(), {{"from", Value(t)},
                               {"to", Value(t)},
                               {"trajectory_over", Value(std::string("trial"))},
                               {"zoom_centre", point(saved.zoom.centre_m)},
                               {"zoom_width_m", Value(saved.zoom.width_m)},
                               {"size", Value(Value::List{Value(std::max(200, saved.width_px)),
                                                          Value(std::max(200, saved.height_px))})}});
  return {"render.stick", params};
}

void save_view_picture(const Scene& scene, const SavedView& saved, const std::filesystem::path& target) {
  std::string ext = target.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".png" && ext != ".svg") throw kinelab::Error(target.string() + ": save as .png or .svg");
  auto [plugin, params] = picture_params(scene, saved);
  params.emplace_back("file", Value(std::string("view.png")));
  params.emplace_back("svg", Value(ext == ".svg"));
  const auto parent = std::filesystem::absolute(target).parent_path();
  const auto temp = parent / (".kinelab-view-" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  std::filesystem::create_directories(temp);
  kinelab::Inputs inputs;
  inputs.add("points", kinelab::Data(std::make_shared<const kinelab::Points3D>(scene.points)));
  if (!scene.events.events.empty()) inputs.add("events", kinelab::Data(std::make_shared<const kinelab::EventList>(scene.events)));
  try {
    run_plugin(plugin, params, inputs, &*scene.model, temp);
    std::filesystem::rename(temp / (ext == ".svg" ? "view.svg" : "view.png"), target);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove_all(temp, ec);
    throw;
  }
  std::filesystem::remove_all(temp);
}

}  // namespace kinelab_view
