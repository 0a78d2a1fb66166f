#include "support/stock_plugin.hpp"

#include "support/test_support.hpp"

namespace kinelab::test {

testing::PluginUnderTest stock_plugin(const std::string& target) {
  return testing::PluginUnderTest::load(binary_dir() / "lib" / "kinelab" / "plugins" / ("kinelab-" + target + ".so"));
}

}  // namespace kinelab::test
