// dlt_coefs.csv (sdk/src/io/dlt_coefs_csv.cpp), read from a file as input.calibration does,
// with and without camera names.
#include <stdexcept>

#include <kinelab/io/calibration_file.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t mode = data[0];
  const auto file = kinelab_fuzz::as_file(data + 1, size - 1, ".csv");
  try {
    std::vector<std::string> names;
    if (mode & 1u) names = {"left", "right"};
    (void)kinelab::io::read_dlt_coefs_csv(file, names);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
