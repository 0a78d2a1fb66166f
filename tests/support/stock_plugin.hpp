#pragma once
// Loading a stock plugin in-process, without the host, for the plugin tests of each area:
// the library from <build>/lib/kinelab/plugins, and parameters as the host hands them.
#include <map>
#include <memory>
#include <string>

#include <kinelab/plugin.hpp>

namespace kinelab::test {

/// The plugin of <build>/lib/kinelab/plugins/kinelab-<target>.so (`target` is the CMake
/// target, e.g. "metric_euler"). Libraries stay loaded until the process exits, so data and
/// exceptions a plugin makes never outlive its code.
std::unique_ptr<Plugin> load_stock_plugin(const std::string& target);

/// `given` plus the declared defaults of parameters not given, as the host hands them to
/// Plugin::create. Throws std::runtime_error (a test bug) for an undeclared parameter or a
/// required one not given.
Params params_with_defaults(const PluginInfo& info, std::map<std::string, Value> given);

}  // namespace kinelab::test
