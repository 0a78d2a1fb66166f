#pragma once
/// \file
/// One camera's frames, as image files or one video file. No pixels are held: a reader
/// decodes a frame on demand from the files named here.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "kinelab/data/metadata.hpp"

namespace kinelab {

/// The frames of one camera. Either `frame_files` lists one image file per frame (in frame
/// order) or `video_file` names a video whose first `frame_count` frames are the sequence.
/// Frame k (0-based row) is source frame `first_frame + k`, at time `t0_s + k / fps`.
/// Pixel convention as Points2D: origin top-left, u to the right, v downwards.
struct ImageSequence {
  std::string camera;                           ///< camera name, matches Points2D::camera
  std::vector<std::filesystem::path> frame_files;  ///< one image per frame; empty for a video
  std::filesystem::path video_file;             ///< the video; empty for image files
  std::int64_t frame_count = 0;                 ///< frames in the sequence
  double fps = 0.0;                             ///< frames per second
  std::int64_t first_frame = 0;                 ///< source frame number of row 0
  double t0_s = 0.0;                            ///< time of row 0, seconds
  int width_px = 0;                             ///< image width, px (0 when unknown)
  int height_px = 0;                            ///< image height, px (0 when unknown)
  Metadata meta;                                ///< subject, source_file, codec, ...

  /// True when the frames come from `video_file`.
  bool is_video() const { return !video_file.empty(); }
  /// Number of frames.
  std::int64_t frames() const { return frame_count; }
  /// Time of row `k` in seconds.
  double time_s(std::int64_t k) const { return t0_s + static_cast<double>(k) / fps; }
};

}  // namespace kinelab
