// input.points2d: one camera's digitized landmarks from a CSV file
// `frame,<landmark>_x,<landmark>_y,...` (pixels; an empty cell or NaN = not digitized).
//
// Pixel convention. kinelab's image coordinates (Points2D) have the origin at the top-left,
// u to the right, v downwards, and the centre of the pixel in column i, row j (both counted
// from 0 at the top-left) at (u, v) = (i, j): the convention of OpenCV, DeepLabCut and
// matplotlib/napari. With `origin: bottom-left` the file counts rows from the bottom with
// the same rule (centre of the bottom-left pixel at (0, 0), v upwards), so the pixel in row
// j from the top has v_file = H − 1 − j, and the reader converts
//     v = (H − 1) − v_file,   u = u_file,    H = image_height.
// That is the exact mirror about the image's middle row (v = (H − 1)/2). The common
// alternative v = H − v_file would move every point one pixel down: it is right only for a
// file whose pixel centres are numbered from 1 (MATLAB; see input.dltdv for DLTdv files).
#include <cmath>
#include <memory>

#include <kinelab/io/csv_header.hpp>
#include <kinelab/io/csv_table.hpp>
#include <kinelab/io/line_end_check.hpp>
#include <kinelab/kinelab.hpp>

#include "points2d_csv_reader.hpp"

namespace {

using kinelab_points2d::Origin;

class Points2dStage final : public kinelab::Stage {
 public:
  Points2dStage(std::filesystem::path file, kinelab_points2d::ReadOptions options)
      : file_(std::move(file)), options_(std::move(options)) {}

  kinelab::Outputs run(const kinelab::Inputs&, kinelab::StageContext& ctx) override {
    kinelab::io::CsvReadOptions csv;
    csv.threads = ctx.threads();
    const auto table = kinelab::io::read_csv(file_, csv);
    if (table.rows > 0)
      if (auto cut = kinelab::io::unterminated_last_line(file_, table.where(table.rows - 1))) ctx.log().warn(*cut);
    kinelab_points2d::ReadReport report;
    kinelab_points2d::ReadOptions options = options_;
    options.threads = ctx.threads();
    auto points = std::make_shared<kinelab::Points2D>(kinelab_points2d::read_points2d(table, options, report));
    if (report.half_missing > 0)
      ctx.log().warn(table.where(report.first_half_missing_row) + ": " + std::to_string(report.half_missing) +
                     " point(s) have only one of x, y; they are treated as not digitized");
    const std::int64_t digitized = report.digitized;
    ctx.log().info("camera '" + points->camera + "': " + std::to_string(points->landmark_count()) + " landmarks, " +
                   std::to_string(points->frames()) + " frames from " + std::to_string(points->first_frame) +
                   ", " + std::to_string(digitized) + " digitized points");
    kinelab::Outputs out;
    points->meta.set(kinelab::meta_keys::source_file, file_.string());
    out.add("points", std::move(points));
    return out;
  }

  // The camera, and the landmarks of the file's header (frame,<landmark>_x,<landmark>_y).
  kinelab::OutputDescriptions describe(const kinelab::InputDescriptions&) const override {
    std::optional<std::vector<std::string>> landmarks;
    if (auto header = kinelab::io::try_read_csv_header(file_)) landmarks = kinelab::io::landmarks_of_header(header->back(), "xy");
    auto d = kinelab::DataDescription::points2d(options_.camera, std::move(landmarks));
    d.cameras_param = "camera";
    kinelab::OutputDescriptions out;
    out.add("points", std::move(d));
    return out;
  }

 private:
  std::filesystem::path file_;
  kinelab_points2d::ReadOptions options_;
};

class Points2dPlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    using kinelab::ParamSpec;
    static const kinelab::PluginInfo info{
        .name = "input.points2d",
        .kind = kinelab::PluginKind::input,
        .version = "1.0.0",
        .summary = "One camera's digitized landmarks from a CSV file frame,<landmark>_x,<landmark>_y,...",
        .doc = "Reads a CSV file whose header is `frame,<landmark>_x,<landmark>_y,...` (pixel coordinates; an "
               "empty cell or `NaN` means not digitized). Landmark names come from the header. Frame numbers "
               "must be whole and increasing; the first row's frame is the first frame, and frames the file "
               "skips become missing rows. A point with only one of x, y is treated as not digitized (with a "
               "warning).\n\n"
               "kinelab's pixel convention: origin at the top-left, u right, v down, the centre of pixel "
               "(column i, row j) at (i, j), counted from 0 (OpenCV, DeepLabCut). With `origin: bottom-left` "
               "the file's v counts up from the bottom row with the same rule and is converted as "
               "v = (image_height - 1) - v_file, the exact mirror about the middle row. (v = H - v_file is "
               "right only for 1-based MATLAB coordinates; DLTdv files have their own reader, input.dltdv.)",
        .inputs = {},
        .outputs = {{"points", kinelab::DataKind::points2d, kinelab::Multiplicity::one,
                     "the camera's landmark image coordinates (px, top-left origin)"}},
        .params = {ParamSpec::path("file", "CSV file with header frame,<landmark>_x,<landmark>_y,...").required(),
                   ParamSpec::string("camera", "Camera name; must match the calibration's camera name").required(),
                   ParamSpec::number("fps", "Frame rate of this camera").unit("Hz").min(1e-9).required(),
                   ParamSpec::choice("origin",
                                     "Where the file's pixel origin is: top-left (v down, kinelab's own) or "
                                     "bottom-left (v up; converted with v = image_height - 1 - v_file)",
                                     {"top-left", "bottom-left"})
                       .def("top-left"),
                   ParamSpec::number("image_height",
                                     "Image height; required with origin: bottom-left, recorded otherwise")
                       .unit("px")
                       .min(1)},
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params, const kinelab::StageSetup&) const override {
    kinelab_points2d::ReadOptions options;
    options.camera = params.string("camera");
    if (options.camera.empty()) throw kinelab::ParamError("camera", "the camera name must not be empty");
    options.fps = params.number("fps");
    options.origin = params.string("origin") == "bottom-left" ? Origin::bottom_left : Origin::top_left;
    if (params.has("image_height")) {
      const double h = params.number("image_height");
      if (h != std::floor(h) || h > 1e6)
        throw kinelab::ParamError("image_height", "image_height must be a whole number of pixels, got " +
                                                      params.value("image_height").to_text());
      options.image_height_px = static_cast<int>(h);
    }
    if (options.origin == Origin::bottom_left && options.image_height_px == 0)
      throw kinelab::ParamError("origin",
                                "origin: bottom-left needs image_height (the image height in pixels) to flip v; "
                                "add image_height: <pixels>");
    return std::make_unique<Points2dStage>(params.path("file"), std::move(options));
  }
};

}  // namespace

KINELAB_PLUGIN(Points2dPlugin)
