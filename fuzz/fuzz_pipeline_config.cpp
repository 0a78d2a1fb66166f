// The pipeline config loader (framework/src/pipeline_config.cpp, yaml_value.cpp): YAML to
// Value, then the schema checks, from a file as `kinelab validate` reads it.
#include <stdexcept>

#include <kinelab/host/pipeline_config.hpp>
#include <kinelab/host/yaml_value.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = kinelab_fuzz::as_file(data, size, ".yaml");
  try {
    (void)kinelab::host::load_pipeline_config(file);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
