#pragma once
// The check every config-error test makes: validate and run both refuse the config with
// exit status 2 and exactly the expected FILE:LINE:COLUMN diagnostics, and run writes nothing.
#include <string>
#include <utility>
#include <vector>

namespace kinelab::test::host {

/// What a config-error case writes and expects.
struct ConfigCase {
  std::string config;  ///< text of p.yaml
  /// Expected error lines, in order. "{file}" stands for p.yaml's absolute path, "{dir}"
  /// for its folder.
  std::vector<std::string> errors;
  std::vector<std::string> extra_args = {};                          ///< e.g. --set a.b=1
  std::vector<std::pair<std::string, std::string>> extra_files = {};  ///< relative path, text
};

/// Runs `kinelab validate` and `kinelab run --out <tmp>/out` on the case with the good
/// fixtures on KINELAB_PLUGIN_PATH, and checks with gtest assertions: exit status 2,
/// the error lines equal `c.errors`, no output folder created.
void expect_config_errors(const ConfigCase& c);

}  // namespace kinelab::test::host
