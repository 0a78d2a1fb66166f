#pragma once
// The stock plugins of this build, loaded in-process through the testing kit
// (kinelab/testing.hpp) with the host's ABI check, for the plugin tests of each area.
#include <string>

#include <kinelab/testing.hpp>

namespace kinelab::test {

/// The plugin of <build>/lib/kinelab/plugins/kinelab-<target>.so (`target` is the CMake
/// target, e.g. "metric_euler").
testing::PluginUnderTest stock_plugin(const std::string& target);

}  // namespace kinelab::test
