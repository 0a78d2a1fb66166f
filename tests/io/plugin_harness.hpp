#pragma once
// Runs a built plugin library in-process, without the host: loads
// <build>/lib/kinelab/plugins/kinelab-<target>.so, builds a stage from parameters (the
// declared defaults applied, as the host does) and runs it with a context that writes
// artifacts into a folder and keeps the log. Libraries stay loaded until the process
// exits, so data and exceptions made by a plugin never outlive its code.
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <kinelab/kinelab.hpp>

namespace kinelab::test {

/// A plugin loaded from the build's plugin folder.
class LoadedPlugin {
 public:
  /// `target` is the CMake target name, e.g. "input_points2d".
  explicit LoadedPlugin(const std::string& target);
  ~LoadedPlugin();
  /// The plugin's declaration.
  const PluginInfo& info() const { return plugin_->info(); }
  /// Builds a stage: `values` plus the declared defaults of parameters not given. Throws
  /// std::runtime_error when a required parameter is missing (a test bug), and whatever
  /// create() throws (ParamError).
  std::unique_ptr<Stage> create(std::map<std::string, Value> values) const;

 private:
  std::unique_ptr<Plugin> plugin_;
};

/// A StageContext for tests: artifacts go to `output_dir`, log lines are kept.
class TestContext final : public StageContext {
 public:
  explicit TestContext(std::filesystem::path output_dir, unsigned threads = 2);
  ~TestContext() override;
  const std::string& stage_id() const override { return id_; }
  Logger& log() override;
  const BodyModel* model() const override { return nullptr; }
  unsigned threads() const override { return threads_; }
  std::filesystem::path write_artifact(const std::string& relative_name, const std::string& description,
                                       const std::function<void(std::ostream&)>& write) override;
  std::filesystem::path write_artifact_file(const std::string& relative_name, const std::string& description,
                                            const std::function<void(const std::filesystem::path&)>& write) override;
  /// Every logged line, "level: message".
  const std::vector<std::string>& lines() const;
  /// Names of the artifacts written, in order.
  const std::vector<std::string>& artifacts() const { return artifacts_; }

 private:
  class KeepingLogger;
  std::string id_ = "test";
  std::filesystem::path dir_;
  unsigned threads_;
  std::unique_ptr<KeepingLogger> logger_;
  std::vector<std::string> artifacts_;
};

/// Runs `plugin` with `params` on `inputs` (port -> values) and returns its outputs.
Outputs run_plugin(const LoadedPlugin& plugin, std::map<std::string, Value> params,
                   const std::vector<std::pair<std::string, Data>>& inputs, TestContext& ctx);

/// All values an Outputs holds on `port` of type T, in order.
template <class T> std::vector<std::shared_ptr<const T>> outputs_of(const Outputs& out, const std::string& port) {
  std::vector<std::shared_ptr<const T>> values;
  for (const auto& [name, data] : out.items())
    if (name == port)
      if (auto p = std::get_if<std::shared_ptr<const T>>(&data)) values.push_back(*p);
  return values;
}

/// tests/io/data/<name> in the source tree.
std::filesystem::path io_data(const std::string& name);

}  // namespace kinelab::test
