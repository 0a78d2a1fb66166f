// input.dltdv's reader (plugins/input/dltdv/xypts_reader.cpp): the header layout, then the rows.
#include <stdexcept>

#include <kinelab/io/csv_table.hpp>

#include "fuzz_input.hpp"
#include "xypts_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t mode = data[0];
  try {
    const auto table = kinelab::io::parse_csv(kinelab_fuzz::as_text(data + 1, size - 1), "fuzz.csv");
    (void)kinelab_dltdv::parse_xypts_header(table);
    kinelab_dltdv::ReadOptions options;
    options.fps = 100;
    switch (mode & 3u) {
      case 0: options.conversion = kinelab_dltdv::Conversion::keep; break;
      case 1: options.conversion = kinelab_dltdv::Conversion::top_left;
              options.image_height_px = {{"cam1", 1080}, {"cam2", 1080}}; break;
      case 2: options.conversion = kinelab_dltdv::Conversion::bottom_left; break;
      default: options.cameras = {"left", "right"}; options.landmarks = {"knee"}; break;
    }
    (void)kinelab_dltdv::read_xypts(table, options);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
