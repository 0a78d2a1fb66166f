// calibration.yaml (sdk/src/io/calibration_yaml.cpp).
#include <stdexcept>

#include <kinelab/io/calibration_file.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)kinelab::io::parse_calibration_yaml(kinelab_fuzz::as_text(data, size), "fuzz.yaml");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
