#pragma once
/// \file
/// The `kinelab` command line.

#include <string>
#include <vector>

namespace kinelab::host {

class PluginRegistry;

/// Exit statuses of the CLI.
enum ExitStatus : int { kExitOk = 0, kExitStageFailed = 1, kExitUsage = 2 };

/// Runs the CLI; returns the exit status (0 ok, 1 a stage failed, 2 usage or config error).
int run_cli(int argc, char** argv);

/// Runs `kinelab ARGS...` in this process for a batch's trial worker (trial_worker.hpp):
/// ARGS is a `run` command line (args[0] == "run"), parsed, checked and run exactly as
/// run_cli does, same messages and exit status, except that plugins come from `registry`,
/// which keeps its scan and its loaded libraries from one call to the next (a folder
/// already scanned is not scanned again).
int run_cli_command(const std::vector<std::string>& args, PluginRegistry& registry);

}  // namespace kinelab::host
