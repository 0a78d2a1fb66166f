#include "support/stock_plugin.hpp"

#include <mutex>
#include <stdexcept>

#include <boost/dll/shared_library.hpp>

#include "support/test_support.hpp"

namespace kinelab::test {

std::unique_ptr<Plugin> load_stock_plugin(const std::string& target) {
  static std::mutex mutex;
  static auto* libraries = new std::map<std::string, boost::dll::shared_library>();  // never unloaded
  std::lock_guard<std::mutex> lock(mutex);
  auto it = libraries->find(target);
  if (it == libraries->end()) {
    const auto file = binary_dir() / "lib" / "kinelab" / "plugins" / ("kinelab-" + target + ".so");
    it = libraries->emplace(target, boost::dll::shared_library(file, boost::dll::load_mode::rtld_now)).first;
  }
  auto& factory = it->second.get_alias<PluginFactory>("kinelab_create_plugin");
  return factory();
}

Params params_with_defaults(const PluginInfo& info, std::map<std::string, Value> given) {
  for (const auto& [name, value] : given) {
    bool declared = false;
    for (const auto& spec : info.params) declared = declared || spec.name == name;
    if (!declared) throw std::runtime_error("test: plugin " + info.name + " declares no parameter '" + name + "'");
  }
  for (const auto& spec : info.params) {
    if (given.count(spec.name)) continue;
    if (spec.default_) given.emplace(spec.name, *spec.default_);
    else if (spec.required_) throw std::runtime_error("test sets no value for required parameter " + spec.name);
  }
  return Params(std::move(given));
}

}  // namespace kinelab::test
