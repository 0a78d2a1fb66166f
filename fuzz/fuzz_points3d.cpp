// input.points3d's reader (sdk/src/io/points3d_csv.cpp), with and without fps, then a
// residuals file read against the points (the same text).
#include <stdexcept>

#include <kinelab/io/csv_table.hpp>
#include <kinelab/io/points3d_csv.hpp>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t mode = data[0];
  try {
    const auto table = kinelab::io::parse_csv(kinelab_fuzz::as_text(data + 1, size - 1), "fuzz.csv");
    kinelab::io::Points3dReadOptions options;
    options.fps = (mode & 1u) ? 100.0 : 0.0;
    options.metres_per_unit = (mode & 2u) ? 0.001 : 1.0;
    kinelab::io::Points3dReadReport report;
    auto points = kinelab::io::read_points3d_csv(table, options, &report);
    if (mode & 4u) kinelab::io::read_residuals_csv(table, points);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
