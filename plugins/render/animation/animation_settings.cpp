#include "animation_settings.hpp"

#include <cstdio>

#include <kinelab/error.hpp>

#include "ffmpeg_pipe.hpp"

namespace kinelab_animation {

using kinelab::ParamError;
using kinelab::ParamSpec;

std::vector<ParamSpec> animation_param_specs() {
  auto specs = kinelab_draw::view_and_window_param_specs();
  for (auto& spec : kinelab_draw::zoom_and_picture_param_specs(
           {"Landmark the zoom follows frame by frame (a missing frame holds the last centre); needs zoom_width_m",
            "Landmarks whose paths are drawn from the first frame of the window up to the current one", 1280, 720}))
    specs.push_back(std::move(spec));
  specs.push_back(ParamSpec::choice("format", "png: a PNG sequence; mp4: an H.264 MP4 made by ffmpeg (must be on "
                                              "PATH: Debian package ffmpeg); both",
                                    {"png", "mp4", "both"})
                      .def("png"));
  specs.push_back(ParamSpec::string("folder", "Folder of the PNG sequence, frame_00001.png ... (inside the output "
                                              "folder)")
                      .def("frames"));
  specs.push_back(ParamSpec::string("file", "MP4 artifact name (ends in .mp4)").def("animation.mp4"));
  specs.push_back(ParamSpec::number("fps", "The video's frame rate; default the trial's (real time)")
                      .unit("Hz").range(1, 1000));
  // The frames are drawn on the CPU (RasterDevice2D) with exact pixel coverage: any value
  // above 0 gives the same smooth lines, 0 none (bench/render, docs/benchmarks.md).
  specs.push_back(ParamSpec::integer("multisamples", "Antialiasing: 0 none (every pixel one colour), any other "
                                                     "value smooth lines (exact pixel coverage; the count no "
                                                     "longer matters)")
                      .range(0, 8).def(4));
  specs.push_back(ParamSpec::string("title", "Title; default: the trial (points meta trial or source_file, else the "
                                             "stage id) and the view")
                      .def(""));
  return specs;
}

AnimationSettings parse_animation_settings(const kinelab::Params& params, const kinelab::BodyModel& model) {
  AnimationSettings s;
  static_cast<kinelab_draw::ViewSettings&>(s) = kinelab_draw::parse_view_settings(params, model);
  const std::string format = params.string("format");
  s.format = format == "mp4" ? Format::mp4 : format == "both" ? Format::both : Format::png;
  s.folder = params.string("folder");
  if (s.folder.empty()) throw ParamError("folder", "expected a folder name inside the output folder, got ''");
  s.file = params.string("file");
  if (s.file.size() < 5 || s.file.substr(s.file.size() - 4) != ".mp4")
    throw ParamError("file", "the video is an MP4: the name must end in .mp4, got '" + s.file + "'");
  if (params.has("fps")) s.fps = params.number("fps");
  s.multisamples = static_cast<int>(params.integer("multisamples"));
  if (s.mp4()) {
    const auto ffmpeg = find_on_path("ffmpeg");
    if (!ffmpeg)
      throw ParamError("format", "format: " + format + " needs ffmpeg, which is not on PATH: install it (Debian: "
                                 "apt-get install ffmpeg) or use format: png");
    s.ffmpeg = *ffmpeg;
  }
  if (model.links.empty())
    throw kinelab::Error("render.animation draws the body model's stick links, and model '" + model.name +
                         "' has none (links:)");
  return s;
}

std::string frame_file(const std::string& folder, std::size_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05zu.png", k + 1);
  return folder + "/" + name;
}

}  // namespace kinelab_animation
