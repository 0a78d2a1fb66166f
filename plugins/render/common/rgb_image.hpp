#pragma once
// An RGB picture in memory, as the PNG writer, ffmpeg's rawvideo pipe and the CPU rasteriser
// (raster_device_2d.hpp) use it.
#include <vector>

namespace kinelab_draw {

/// RGB pixels, 3 bytes a pixel, rows from the TOP (as PNG files and ffmpeg's rawvideo).
struct RgbImage {
  int width_px = 0, height_px = 0;
  std::vector<unsigned char> rgb;  ///< width_px * height_px * 3
};

}  // namespace kinelab_draw
