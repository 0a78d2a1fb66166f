#include "plugin_harness.hpp"

#include <stdexcept>

#include "support/stock_plugin.hpp"
#include "support/test_support.hpp"

namespace kinelab::test {
namespace {

class RecordingLogger final : public Logger {
 public:
  explicit RecordingLogger(std::vector<LogLine>& lines) : lines_(lines) {}
  void log(LogLevel level, std::string_view message) override { lines_.push_back({level, std::string(message)}); }

 private:
  std::vector<LogLine>& lines_;
};

class TestContext final : public StageContext {
 public:
  TestContext(std::vector<LogLine>& lines, const BodyModel* model) : logger_(lines), model_(model) {}
  const std::string& stage_id() const override { return id_; }
  Logger& log() override { return logger_; }
  const BodyModel* model() const override { return model_; }
  unsigned threads() const override { return 1; }
  std::filesystem::path write_artifact(const std::string& name, const std::string&,
                                       const std::function<void(std::ostream&)>&) override {
    throw Error("test context: metric stages write no artifacts (asked for " + name + ")");
  }
  std::filesystem::path write_artifact_file(const std::string& name, const std::string&,
                                            const std::function<void(const std::filesystem::path&)>&) override {
    throw Error("test context: metric stages write no artifacts (asked for " + name + ")");
  }

 private:
  std::string id_ = "test";
  RecordingLogger logger_;
  const BodyModel* model_;
};

}  // namespace

Eigen::VectorXd StageRun::column(const std::string& name) const {
  const auto c = series->index(name);
  if (!c) throw std::runtime_error("series has no column '" + name + "'");
  return series->values.col(*c);
}

bool StageRun::logged(LogLevel level, const std::string& text) const {
  for (const auto& l : log)
    if (l.level == level && l.message.find(text) != std::string::npos) return true;
  return false;
}

LoadedPlugin::LoadedPlugin(const std::string& target) : plugin_(load_stock_plugin(target)) {}

LoadedPlugin::~LoadedPlugin() = default;

Params LoadedPlugin::params(std::map<std::string, Value> given) const {
  return params_with_defaults(plugin_->info(), std::move(given));
}

std::unique_ptr<Stage> LoadedPlugin::create(std::map<std::string, Value> given, const BodyModel* model) const {
  StageSetup setup;
  setup.stage_id = "test";
  setup.model = model;
  return plugin_->create(params(std::move(given)), setup);
}

StageRun LoadedPlugin::run(std::map<std::string, Value> given, std::shared_ptr<const Points3D> points,
                           const BodyModel* model) const {
  auto stage = create(std::move(given), model);
  Inputs inputs;
  inputs.add("points", Data(std::move(points)));
  StageRun result;
  TestContext ctx(result.log, model);
  Outputs outputs = stage->run(inputs, ctx);
  for (const auto& [port, data] : outputs.items())
    if (port == "series") result.series = std::get<std::shared_ptr<const SeriesSet>>(data);
  if (!result.series) throw std::runtime_error("stage gave no 'series' output");
  return result;
}

Value pair(const std::string& from, const std::string& to) { return Value(Value::List{Value(from), Value(to)}); }

std::shared_ptr<Points3D> make_points(const std::vector<std::string>& landmarks, Eigen::Index frames, double fps) {
  auto p = std::make_shared<Points3D>();
  p->landmarks = landmarks;
  p->fps = fps;
  p->resize_missing(frames);
  return p;
}

void set_point(Points3D& points, const std::string& name, Eigen::Index f, const Eigen::Vector3d& xyz_m) {
  const auto l = points.landmark_index(name);
  if (!l) throw std::runtime_error("no landmark '" + name + "'");
  points.at(f, *l) = xyz_m;
}

}  // namespace kinelab::test
