#pragma once
// Helpers of the io plugin tests: the plugins run through the testing kit
// (kinelab/testing.hpp, loaded by support/stock_plugin.hpp); these read its records back in
// the form the tests compare, and find the test data.
#include <filesystem>
#include <string>
#include <vector>

#include <kinelab/testing.hpp>

#include "support/stock_plugin.hpp"

namespace kinelab::test {

/// Every line `ctx` recorded, as "level: message" (e.g. "warn: the cameras' ...").
std::vector<std::string> log_text(const testing::TestContext& ctx);

/// The names of the artifacts `ctx` recorded, in order.
std::vector<std::string> artifact_names(const testing::TestContext& ctx);

/// tests/io/data/<name> in the source tree.
std::filesystem::path io_data(const std::string& name);

}  // namespace kinelab::test
