#include "scene_loader.hpp"

#include <algorithm>

#include <kinelab/error.hpp>
#include <kinelab/data/metadata.hpp>
#include <kinelab/io/csv_table.hpp>

#include "kinelab/host/body_model_loader.hpp"
#include <kinelab/json.hpp>
#include "plugin_stage.hpp"

namespace kinelab_view {
namespace {

std::string lower_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

// The model file run.json records ({"model": {"file": ...}}), or empty when it names none.
std::filesystem::path model_of_run(const std::filesystem::path& run_json) {
  const kinelab::Value run = kinelab::load_json_file(run_json);
  const kinelab::Value* model = run.is_map() ? run.find("model") : nullptr;
  const kinelab::Value* file = model && model->is_map() ? model->find("file") : nullptr;
  return file && file->is_string() ? std::filesystem::path(file->as_string()) : std::filesystem::path();
}

kinelab::Points3D read_points(const std::filesystem::path& file) {
  const bool c3d = lower_extension(file) == ".c3d";
  const std::string plugin = c3d ? "input.c3d" : "input.points3d";
  const auto run = run_plugin(plugin, {{"file", kinelab::Value(file.string())}}, kinelab::Inputs(), nullptr);
  return *one_output<kinelab::Points3D>(run.outputs, "points", plugin);
}

}  // namespace

kinelab::EventList read_events_csv(const std::filesystem::path& file) {
  kinelab::io::CsvReadOptions options;
  options.text_columns = {1, 2};
  const auto table = kinelab::io::read_csv(file, options);
  const auto time = table.column("time_s"), name = table.column("event"), detail = table.column("detail");
  if (!time || !name) throw kinelab::Error(file.string() + ": an events file needs the columns time_s and event");
  kinelab::EventList list;
  for (std::size_t r = 0; r < table.rows; ++r)
    list.events.push_back({table.text_at(r, *name), table.at(r, *time), detail ? table.text_at(r, *detail) : ""});
  list.meta.set(kinelab::meta_keys::source_file, file.string());
  return list;
}

Scene load_scene(const std::filesystem::path& target, const std::filesystem::path& model) {
  std::error_code ec;
  if (!std::filesystem::exists(target, ec)) throw kinelab::Error(target.string() + ": no such file or folder");
  Scene scene;
  std::filesystem::path model_file = model;
  if (std::filesystem::is_directory(target, ec)) {
    const auto points = target / "points3d.csv";
    if (!std::filesystem::is_regular_file(points, ec))
      throw kinelab::Error(target.string() + ": not a run folder (no points3d.csv; give the folder `kinelab run --out` wrote)");
    scene.points = read_points(points);
    scene.source = points.string();
    if (const auto events = target / "events.csv"; std::filesystem::is_regular_file(events, ec))
      scene.events = read_events_csv(events);
    if (model_file.empty())
      if (const auto run_json = target / "run.json"; std::filesystem::is_regular_file(run_json, ec))
        model_file = model_of_run(run_json);
    scene.title = std::filesystem::absolute(target).lexically_normal().filename().string();
  } else {
    scene.points = read_points(target);
    scene.source = target.string();
    scene.title = target.filename().string();
  }
  if (scene.points.frames() < 1) throw kinelab::Error(scene.source + ": no frames");
  if (!model_file.empty()) scene.model = kinelab::host::load_body_model(model_file);
  scene.resolve_links();
  return scene;
}

}  // namespace kinelab_view
