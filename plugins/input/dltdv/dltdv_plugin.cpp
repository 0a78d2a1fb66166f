// input.dltdv: a DLTdv / Argus `xypts.csv` (all cameras of a capture at once).
//
// Layout: one row per frame (row 1 of the data is frame 1: DLTdv numbers frames from 1),
// columns pt1_cam1_X, pt1_cam1_Y, pt1_cam2_X, pt1_cam2_Y, ..., pt2_cam1_X, ... (Argus also
// writes <track>_cam_<k>_x), NaN where a point was not digitized. The rows of all cameras
// are already on one frame base (DLTdv applies its camera offsets while digitizing), so the
// cameras share one fps.
//
// Pixel origin. DLTdv up to version 7 flips every video frame (flipud) and shows it with
// MATLAB's y axis pointing up, so its xypts coordinates have the origin at the bottom-left,
// y up, and MATLAB's 1-based pixel centres (the centre of the bottom-left pixel is (1, 1)).
// Argus writes the same bottom-left convention for DLTdv compatibility. DLTdv 8 stopped
// flipping: its coordinates are top-left, y down, still 1-based. (Sources: DLTdv5-7 source,
// `imdat = flipud(...)` before click-to-pixel lookups `imdat(y, x)`; DLTdv8's mediaRead2.m
// and netApply.m index image rows by y directly; the DLC-to-DLTdv converter by B. Jackson
// flips y "for Argus and DLTdv versions 1-7, set to False for DLTdv8".)
//
// A DLT calibration absorbs any such flip or shift of the image axes (u' = a u + b keeps
// the DLT form), so the right conversion depends on where the calibration comes from:
// - `origin: keep` (default): use the coordinates as the file has them. Correct when the
//   DLT coefficients come from the same tool (DLTdv's/easyWand's dlt_coefs.csv read with
//   input.calibration): both are in the tool's own convention.
// - `origin: bottom-left` (DLTdv 1-7, Argus): u = x - 1, v = H - y (H = image_height).
//   Row j from the top (0-based) has y = H - j, so this is exact, not H - 1 - y.
// - `origin: top-left` (DLTdv 8): u = x - 1, v = y - 1.
// Both conversions give kinelab's convention (the centre of the top-left pixel at (0, 0),
// v down): use them when the calibration's image points are in kinelab's convention, or
// when the points are overlaid on video.
#include <cmath>
#include <memory>

#include <kinelab/io/csv_header.hpp>
#include <kinelab/io/csv_table.hpp>
#include <kinelab/io/line_end_check.hpp>
#include <kinelab/kinelab.hpp>

#include "xypts_reader.hpp"

namespace {

using kinelab_dltdv::Conversion;

class DltdvStage final : public kinelab::Stage {
 public:
  DltdvStage(std::filesystem::path file, kinelab_dltdv::ReadOptions options)
      : file_(std::move(file)), options_(std::move(options)) {}

  // One Points2D per camera of the file's header (names from `cameras` / `landmarks` when
  // given); unknown when the header cannot be read or does not fit (the run says why).
  kinelab::OutputDescriptions describe(const kinelab::InputDescriptions&) const override {
    kinelab::OutputDescriptions out;
    std::optional<kinelab_dltdv::XyptsLayout> layout;
    if (auto header = kinelab::io::try_read_csv_header(file_)) {
      std::string line;
      for (const auto& cell : header->back()) line += (line.empty() ? "" : ",") + cell;
      try {
        layout = kinelab_dltdv::parse_xypts_header(kinelab::io::parse_csv(line + "\n", file_.string()));
      } catch (const kinelab::Error&) {
      }
    }
    const auto cams = layout ? static_cast<std::size_t>(layout->cameras) : 0;
    const bool fits = layout && (options_.cameras.empty() || options_.cameras.size() == cams) &&
                      (options_.landmarks.empty() || options_.landmarks.size() == layout->tracks.size());
    if (!fits) {
      out.add("points", kinelab::DataDescription::unknown(kinelab::DataKind::points2d));
      return out;
    }
    for (std::size_t k = 0; k < cams; ++k)
      out.add("points", kinelab::DataDescription::points2d(
                            options_.cameras.empty() ? "cam" + std::to_string(k + 1) : options_.cameras[k],
                            options_.landmarks.empty() ? layout->tracks : options_.landmarks));
    return out;
  }

  kinelab::Outputs run(const kinelab::Inputs&, kinelab::StageContext& ctx) override {
    kinelab::io::CsvReadOptions csv;
    csv.threads = ctx.threads();
    const auto table = kinelab::io::read_csv(file_, csv);
    if (table.rows > 0)
      if (auto cut = kinelab::io::unterminated_last_line(file_, table.where(table.rows - 1))) ctx.log().warn(*cut);
    auto cameras = kinelab_dltdv::read_xypts(table, options_);
    for (const auto& [name, height] : options_.image_height_px) {
      bool found = false;
      for (const auto& c : cameras) found = found || c.camera == name;
      if (!found) throw kinelab::DataError("image_height names camera '" + name + "', which is not in the file's cameras");
    }
    kinelab::Outputs out;
    for (auto& c : cameras) {
      ctx.log().info("camera '" + c.camera + "': " + std::to_string(c.landmark_count()) + " points, " +
                     std::to_string(c.frames()) + " frames");
      c.meta.set(kinelab::meta_keys::source_file, file_.string());
      out.add("points", std::make_shared<kinelab::Points2D>(std::move(c)));
    }
    return out;
  }

 private:
  std::filesystem::path file_;
  kinelab_dltdv::ReadOptions options_;
};

class DltdvPlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    using kinelab::ParamSpec;
    static const kinelab::PluginInfo info{
        .name = "input.dltdv",
        .kind = kinelab::PluginKind::input,
        .version = "1.0.0",
        .summary = "All cameras' digitized points from a DLTdv / Argus xypts.csv",
        .doc = "Reads `xypts.csv` as written by DLTdv (columns `pt1_cam1_X, pt1_cam1_Y, pt1_cam2_X, ...`) or "
               "Argus (`<track>_cam_<k>_x`), one Points2D per camera. Row 1 of the data is frame 1 (DLTdv "
               "numbers frames from 1); the rows of all cameras are on one frame base.\n\n"
               "Pixel origin: DLTdv 1-7 and Argus use the bottom-left corner with y up and 1-based (MATLAB) "
               "pixel centres; DLTdv 8 uses the top-left, y down, 1-based. `origin: keep` (default) leaves "
               "the coordinates as they are, which is right when the DLT coefficients come from the same "
               "tool (the DLT absorbs the flip). `bottom-left` converts to kinelab's convention with "
               "u = x - 1, v = image_height - y; `top-left` with u = x - 1, v = y - 1.",
        .inputs = {},
        .outputs = {{"points", kinelab::DataKind::points2d, kinelab::Multiplicity::many,
                     "one camera's image coordinates per camera, in camera order"}},
        .params = {ParamSpec::path("file", "DLTdv / Argus xypts.csv").required(),
                   ParamSpec::number("fps", "Frame rate of the rows").unit("Hz").min(1e-9).required(),
                   ParamSpec::string_list("landmarks",
                                          "Landmark names for pt1..ptN in file order (default: the file's point "
                                          "names, e.g. pt1)"),
                   ParamSpec::string_list("cameras",
                                          "Camera names for cam1..camN; must match the calibration's cameras "
                                          "(default: cam1..camN)"),
                   ParamSpec::choice("origin",
                                     "Convert the coordinates: keep (as in the file), bottom-left (DLTdv 1-7, "
                                     "Argus: u = x - 1, v = image_height - y) or top-left (DLTdv 8: u = x - 1, "
                                     "v = y - 1)",
                                     {"keep", "bottom-left", "top-left"})
                       .def("keep"),
                   ParamSpec::number_map("image_height",
                                         "Image height of each camera (camera -> px); required for origin: "
                                         "bottom-left")
                       .unit("px")
                       .min(1)},
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params, const kinelab::StageSetup&) const override {
    kinelab_dltdv::ReadOptions options;
    options.fps = params.number("fps");
    if (params.has("landmarks")) options.landmarks = params.string_list("landmarks");
    if (params.has("cameras")) options.cameras = params.string_list("cameras");
    check_unique("landmarks", options.landmarks);
    check_unique("cameras", options.cameras);
    const auto& origin = params.string("origin");
    options.conversion = origin == "bottom-left" ? Conversion::bottom_left
                         : origin == "top-left"  ? Conversion::top_left
                                                 : Conversion::keep;
    if (params.has("image_height"))
      for (const auto& [camera, h] : params.number_map("image_height")) {
        if (h != std::floor(h) || h > 1e6)
          throw kinelab::ParamError("image_height", "image_height of camera '" + camera +
                                                        "' must be a whole number of pixels");
        options.image_height_px[camera] = static_cast<int>(h);
      }
    if (options.conversion == Conversion::bottom_left) {
      if (options.image_height_px.empty())
        throw kinelab::ParamError("origin", "origin: bottom-left needs image_height (camera -> image height in px)");
      for (const auto& c : options.cameras)
        if (!options.image_height_px.count(c))
          throw kinelab::ParamError("image_height", "camera '" + c + "' has no image_height; origin: bottom-left "
                                                    "needs the image height of every camera");
    }
    return std::make_unique<DltdvStage>(params.path("file"), std::move(options));
  }

 private:
  static void check_unique(const char* param, const std::vector<std::string>& names) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i].empty()) throw kinelab::ParamError(param, std::string(param) + " has an empty name");
      for (std::size_t j = 0; j < i; ++j)
        if (names[i] == names[j])
          throw kinelab::ParamError(param, std::string(param) + " names '" + names[i] + "' twice");
    }
  }
};

}  // namespace

KINELAB_PLUGIN(DltdvPlugin)
