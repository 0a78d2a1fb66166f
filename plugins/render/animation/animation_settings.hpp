#pragma once
// The parameters of render.animation: the view parameters render.stick has (view_settings.hpp),
// the output format (PNG sequence, MP4 through ffmpeg, or both), the names, the video's rate.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <kinelab/data/body_model.hpp>
#include <kinelab/params.hpp>

#include "view_settings.hpp"

namespace kinelab_animation {

/// What render.animation writes.
enum class Format { invalid = 0, png, mp4, both };

/// Everything render.animation draws with, checked.
struct AnimationSettings : kinelab_draw::ViewSettings {
  Format format = Format::png;         ///< PNG sequence, MP4 or both
  std::string folder = "frames";       ///< the PNG sequence's folder (frame_00001.png ...)
  std::string file = "animation.mp4";  ///< the MP4's artifact name
  std::optional<double> fps;           ///< the video's frame rate (unset: the trial's)
  std::filesystem::path ffmpeg;        ///< ffmpeg found on PATH (when an MP4 is asked for)
  int multisamples = 4;                ///< 0: no antialiasing; above 0: antialiased (exact coverage)
  bool pngs() const { return format == Format::png || format == Format::both; }
  bool mp4() const { return format == Format::mp4 || format == Format::both; }
};

/// The declaration of every parameter (PluginInfo::params).
std::vector<kinelab::ParamSpec> animation_param_specs();

/// Checks what the declaration cannot express, finds ffmpeg on PATH when an MP4 is asked for,
/// and builds the settings. Throws kinelab::ParamError naming the parameter: for `format`
/// when ffmpeg is missing (install the Debian package ffmpeg, or use format: png).
AnimationSettings parse_animation_settings(const kinelab::Params& params, const kinelab::BodyModel& model);

/// frame_00001.png for k = 0, in `folder`.
std::string frame_file(const std::string& folder, std::size_t k);

}  // namespace kinelab_animation
