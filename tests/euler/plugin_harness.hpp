#pragma once
// Runs a built metric plugin (support/stock_plugin.hpp loads it and fills defaults from its
// ParamSpecs) on given Points3D, recording the log. Used by the plugin tests of tests/euler.
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <kinelab/kinelab.hpp>

namespace kinelab::test {

/// One log line of a stage.
struct LogLine {
  LogLevel level = LogLevel::invalid;  ///< level
  std::string message;                 ///< text
};

/// What a stage run gave.
struct StageRun {
  std::shared_ptr<const SeriesSet> series;  ///< the "series" output
  std::vector<LogLine> log;                 ///< everything logged
  /// Column `name` of the series; fails the test (throws) when absent.
  Eigen::VectorXd column(const std::string& name) const;
  /// True when some log line of `level` contains `text`.
  bool logged(LogLevel level, const std::string& text) const;
};

/// A loaded stock plugin (its library stays loaded until the process exits).
class LoadedPlugin {
 public:
  /// Loads <build>/lib/kinelab/plugins/kinelab-<target>.so, e.g. target "metric_euler".
  explicit LoadedPlugin(const std::string& target);
  ~LoadedPlugin();
  LoadedPlugin(const LoadedPlugin&) = delete;
  LoadedPlugin& operator=(const LoadedPlugin&) = delete;

  /// The plugin.
  const Plugin& plugin() const { return *plugin_; }
  /// Params as the host would hand them: `given` plus the declared defaults. Throws
  /// std::runtime_error for a parameter the plugin does not declare or a required one not given.
  Params params(std::map<std::string, Value> given) const;
  /// create() with `given` params and `model` (may be null).
  std::unique_ptr<Stage> create(std::map<std::string, Value> given, const BodyModel* model = nullptr) const;
  /// create() then run() on `points`.
  StageRun run(std::map<std::string, Value> given, std::shared_ptr<const Points3D> points,
               const BodyModel* model = nullptr) const;

 private:
  std::unique_ptr<Plugin> plugin_;
};

/// A Value list of strings: landmark pair [from, to].
Value pair(const std::string& from, const std::string& to);

/// Points3D with `landmarks`, `frames` rows at `fps`, all missing; fill with set().
std::shared_ptr<Points3D> make_points(const std::vector<std::string>& landmarks, Eigen::Index frames, double fps);
/// Sets landmark `name` in frame `f`.
void set_point(Points3D& points, const std::string& name, Eigen::Index f, const Eigen::Vector3d& xyz_m);

}  // namespace kinelab::test
