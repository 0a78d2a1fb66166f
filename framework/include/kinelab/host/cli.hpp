#pragma once
/// \file
/// The `kinelab` command line.

namespace kinelab::host {

/// Exit statuses of the CLI.
enum ExitStatus : int { kExitOk = 0, kExitStageFailed = 1, kExitUsage = 2 };

/// Runs the CLI; returns the exit status (0 ok, 1 a stage failed, 2 usage or config error).
int run_cli(int argc, char** argv);

}  // namespace kinelab::host
