#pragma once
// What every stock picture's parameters and titles share: the image size, the PNG artifact
// name and its SVG sibling, and the trial's name for default titles.
#include <string>

#include <kinelab/data/metadata.hpp>
#include <kinelab/params.hpp>

namespace kinelab_draw {

/// An image size, pixels.
struct ImageSize {
  int width_px = 0, height_px = 0;
};

/// Parameter `size` as [width, height] in whole pixels. Throws kinelab::ParamError.
ImageSize parse_image_size(const kinelab::Params& params);

/// Parameter `file`, which must end in .png. Throws kinelab::ParamError.
std::string parse_png_file(const kinelab::Params& params);


/// The trial's name for a default title: the data's meta `trial`, else the name of its
/// `source_file`, else `fallback` (the renderers pass their stage id).
std::string trial_name(const kinelab::Metadata& meta, const std::string& fallback);

}  // namespace kinelab_draw
