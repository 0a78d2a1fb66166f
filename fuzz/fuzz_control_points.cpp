// calibrate.dlt's control-point and image-point readers
// (plugins/calibrate/dlt/calibration_points_csv.cpp). The input is split at the first
// line "----": control points before it, image points after (the whole input is both when
// there is no such line).
#include <stdexcept>

#include "calibration_points_csv.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(kinelab_fuzz::as_text(data, size));
  const auto split = text.find("\n----\n");
  const std::string control_text = split == std::string::npos ? text : text.substr(0, split + 1);
  const std::string image_text = split == std::string::npos ? text : text.substr(split + 6);
  const auto control_file = kinelab_fuzz::as_file(reinterpret_cast<const std::uint8_t*>(control_text.data()),
                                                  control_text.size(), "-control.csv");
  const auto image_file = kinelab_fuzz::as_file(reinterpret_cast<const std::uint8_t*>(image_text.data()),
                                                image_text.size(), "-image.csv");
  try {
    const auto control = kinelab_calibrate_dlt::read_control_points(control_file, 100.0);
    (void)kinelab_calibrate_dlt::read_image_points(image_file, control);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
