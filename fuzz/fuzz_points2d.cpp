// input.points2d's reader (plugins/input/points2d/points2d_csv_reader.cpp) on parse_csv's table.
#include <stdexcept>

#include <kinelab/io/csv_table.hpp>

#include "fuzz_input.hpp"
#include "points2d_csv_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t mode = data[0];
  try {
    const auto table = kinelab::io::parse_csv(kinelab_fuzz::as_text(data + 1, size - 1), "fuzz.csv");
    kinelab_points2d::ReadOptions options;
    options.camera = "left";
    options.fps = 100;
    if (mode & 1u) {
      options.origin = kinelab_points2d::Origin::bottom_left;
      options.image_height_px = 1080;
    }
    options.threads = (mode & 2u) ? 2 : 1;
    kinelab_points2d::ReadReport report;
    (void)kinelab_points2d::read_points2d(table, options, report);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
