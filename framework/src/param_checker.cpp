#include "kinelab/host/param_checker.hpp"

// The checks themselves are the SDK's (kinelab/params.hpp), shared with the testing kit.
namespace kinelab::host {

Value resolve_paths(const ParamSpec& spec, const Value& value, const std::filesystem::path& base_dir) {
  return kinelab::resolve_param_paths(spec, value, base_dir);
}

}  // namespace kinelab::host
