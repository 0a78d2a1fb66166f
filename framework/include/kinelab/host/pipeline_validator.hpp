#pragma once
/// \file
/// Checking a whole pipeline against the plugins before anything runs.

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <kinelab/plugin.hpp>

#include "kinelab/host/pipeline_config.hpp"
#include "kinelab/host/plugin_registry.hpp"

namespace kinelab::host {

/// One routed input: values of output port `output_port` of stage `stage` go to input port
/// `input_port` of the stage that holds the route.
struct InputRoute {
  std::string stage;        ///< source stage id
  std::string output_port;  ///< the source's output port
  std::string input_port;   ///< the receiving stage's input port
};

/// A stage ready to run: its plugin, checked parameters and the built Stage object.
struct ValidatedStage {
  const StageConfig* config = nullptr;
  const LoadedPlugin* plugin = nullptr;
  Params params;
  std::shared_ptr<Stage> stage;               ///< built at validation; its deleter keeps the library loaded
  /// Input routing, in the order of the config's `inputs:` (the order a `many` port receives).
  std::vector<InputRoute> routes;
};

/// A checked pipeline.
struct ValidatedPipeline {
  PipelineConfig config;
  std::shared_ptr<const BodyModel> model;  ///< shared: stages may keep pointers to it
  std::vector<ValidatedStage> stages;               ///< in run order (inputs before their users)
  std::vector<std::filesystem::path> input_files;   ///< config, model and every path parameter
  /// The stage called `id`, or nullptr.
  const ValidatedStage* find(const std::string& id) const;
};

/// Checks everything a run needs: plugins exist and are not in conflict, parameters are
/// known, typed and in range, required parameters and inputs are present, input types
/// match declared ports, no cycles, the body model loads, and each plugin accepts its
/// parameters (Plugin::create). Throws ConfigError with every problem found.
ValidatedPipeline validate_pipeline(PipelineConfig config, const PluginRegistry& registry);

}  // namespace kinelab::host
