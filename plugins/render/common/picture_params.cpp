#include "picture_params.hpp"

#include <cmath>
#include <filesystem>

#include <kinelab/error.hpp>

namespace kinelab_draw {

ImageSize parse_image_size(const kinelab::Params& params) {
  const auto size = params.number_list("size");
  if (size.size() != 2 || size[0] != std::floor(size[0]) || size[1] != std::floor(size[1]))
    throw kinelab::ParamError("size", "expected [width, height] in whole pixels, e.g. [1600, 900]");
  return {static_cast<int>(size[0]), static_cast<int>(size[1])};
}

std::string parse_png_file(const kinelab::Params& params) {
  const std::string file = params.string("file");
  if (file.size() < 5 || file.substr(file.size() - 4) != ".png")
    throw kinelab::ParamError("file", "the picture is a PNG: the name must end in .png, got '" + file + "'");
  return file;
}

std::string trial_name(const kinelab::Metadata& meta, const std::string& fallback) {
  std::string trial = meta.get(kinelab::meta_keys::trial);
  if (trial.empty()) trial = std::filesystem::path(meta.get(kinelab::meta_keys::source_file)).filename().string();
  return trial.empty() ? fallback : trial;
}

}  // namespace kinelab_draw
