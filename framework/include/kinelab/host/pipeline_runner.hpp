#pragma once
/// \file
/// Running a validated pipeline.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <spdlog/logger.h>

#include "kinelab/host/output_folder.hpp"
#include "kinelab/host/pipeline_validator.hpp"

namespace kinelab::host {

/// One stage's outcome, for run.json.
struct StageRecord {
  std::string id;
  std::string plugin;
  std::string plugin_version;
  std::filesystem::path library;
  double duration_s = 0.0;
  bool ok = false;
  std::string error;                  ///< when !ok
  std::vector<std::string> outputs;   ///< one summary line per output value
};

/// The outcome of a run.
struct RunResult {
  bool ok = false;
  std::string error;                  ///< "stage 'x' (plugin) failed: ..." when !ok
  std::vector<StageRecord> stages;    ///< stages that ran (the failed one last)
  double duration_s = 0.0;
};

/// Options of a run.
struct RunOptions {
  unsigned threads = 0;  ///< threads a stage may use; 0 = all hardware threads
};

/// "Points3D: 1200 frames x 15 landmarks at 100 Hz" and the like.
std::string summarize(const Data& data);

/// Runs every stage in order, routing outputs to inputs by kind without copying data.
/// Plugin exceptions are caught at the boundary and reported with stage id and plugin
/// name; the run stops at the first failing stage.
RunResult run_pipeline(const ValidatedPipeline& pipeline, OutputFolder& out, const RunOptions& options,
                       const std::shared_ptr<spdlog::logger>& log);

}  // namespace kinelab::host
