// Body models (framework/src/body_model_loader.cpp), from a file as the host reads them.
#include <stdexcept>

#include <kinelab/host/body_model_loader.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = kinelab_fuzz::as_file(data, size, ".yaml");
  try {
    (void)kinelab::host::load_body_model(file);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
