// input.deeplabcut: one camera's body parts from a DeepLabCut analysis CSV.
//
// Format (DeepLabCut's `analyze_videos(..., save_as_csv=True)`): header rows
//   scorer,<network>,<network>,...
//   [individuals,<animal>,...]          (multi-animal projects only)
//   bodyparts,<part>,<part>,<part>,...
//   coords,x,y,likelihood,x,y,likelihood,...
// then one row per video frame: the frame index, then x, y, likelihood per body part.
// Pixel coordinates are DeepLabCut's own, top-left origin with 0-based pixel centres,
// which is kinelab's convention: they are not converted. A point whose likelihood is
// under `min_likelihood`, or whose x, y or likelihood is empty/NaN, is missing.
#include <cstdio>
#include <memory>

#include <kinelab/io/csv_header.hpp>
#include <kinelab/io/csv_table.hpp>
#include <kinelab/io/line_end_check.hpp>
#include <kinelab/kinelab.hpp>

#include "deeplabcut_reader.hpp"

namespace {

class DeeplabcutStage final : public kinelab::Stage {
 public:
  DeeplabcutStage(std::filesystem::path file, kinelab_deeplabcut::ReadOptions options)
      : file_(std::move(file)), options_(std::move(options)) {}

  // The camera, and the body parts of the file's header rows (read through the same
  // reader, on the header alone); landmarks unknown when the header cannot be read.
  kinelab::OutputDescriptions describe(const kinelab::InputDescriptions&) const override {
    std::optional<std::vector<std::string>> landmarks;
    if (auto header = kinelab::io::try_read_csv_header(file_, 4)) {
      auto text_of = [&](std::size_t rows) {
        std::string text;
        for (std::size_t r = 0; r < rows && r < header->size(); ++r) {
          std::string line;
          for (const auto& cell : (*header)[r]) line += (line.empty() ? "" : ",") + cell;
          text += line + "\n";
        }
        return text;
      };
      try {
        kinelab::io::CsvReadOptions csv;
        csv.header_rows = kinelab_deeplabcut::count_header_rows(text_of(header->size()), file_.string());
        kinelab_deeplabcut::ReadReport report;
        const auto table = kinelab::io::parse_csv(text_of(csv.header_rows), file_.string(), csv);
        landmarks = kinelab_deeplabcut::read_deeplabcut(table, options_, report).landmarks;
      } catch (const kinelab::Error&) {
      }
    }
    auto d = kinelab::DataDescription::points2d(options_.camera, std::move(landmarks));
    d.cameras_param = "camera";
    kinelab::OutputDescriptions out;
    out.add("points", std::move(d));
    return out;
  }

  kinelab::Outputs run(const kinelab::Inputs&, kinelab::StageContext& ctx) override {
    const std::string text = kinelab::io::read_text_file(file_);
    kinelab::io::CsvReadOptions csv;
    csv.threads = ctx.threads();
    csv.header_rows = kinelab_deeplabcut::count_header_rows(text, file_.string());
    kinelab_deeplabcut::check_frame_index(text, csv.header_rows, file_.string());
    const auto table = kinelab::io::parse_csv(text, file_.string(), csv);
    if (table.rows > 0)
      if (auto cut = kinelab::io::unterminated_last_line(file_, table.where(table.rows - 1))) ctx.log().warn(*cut);
    kinelab_deeplabcut::ReadReport report;
    auto points = std::make_shared<kinelab::Points2D>(kinelab_deeplabcut::read_deeplabcut(table, options_, report));
    ctx.log().info("camera '" + points->camera + "': " + std::to_string(points->landmark_count()) + " body parts, " +
                   std::to_string(points->frames()) + " frames; " + std::to_string(report.below_threshold) + " of " +
                   std::to_string(report.detections) + " detections under likelihood " + likelihood_text() +
                   " set missing");
    kinelab::Outputs out;
    points->meta.set(kinelab::meta_keys::source_file, file_.string());
    out.add("points", std::move(points));
    return out;
  }

 private:
  std::string likelihood_text() const {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", options_.min_likelihood);
    return buffer;
  }

  std::filesystem::path file_;
  kinelab_deeplabcut::ReadOptions options_;
};

class DeeplabcutPlugin final : public kinelab::Plugin {
 public:
  const kinelab::PluginInfo& info() const override {
    using kinelab::ParamSpec;
    static const kinelab::PluginInfo info{
        .name = "input.deeplabcut",
        .kind = kinelab::PluginKind::input,
        .version = "1.0.0",
        .summary = "One camera's body parts from a DeepLabCut analysis CSV",
        .doc = "Reads the CSV DeepLabCut writes for an analysed video: header rows `scorer`, optionally "
               "`individuals`, `bodyparts`, `coords` (x, y, likelihood per body part), then one row per frame "
               "starting with the frame index. Landmark names are the body parts (multi-animal files: "
               "`<individual>_<bodypart>` unless `individual` selects one animal). Points with a likelihood "
               "under `min_likelihood` are missing. DeepLabCut's pixel convention (top-left origin, 0-based "
               "pixel centres) is kinelab's, so coordinates are not converted.",
        .inputs = {},
        .outputs = {{"points", kinelab::DataKind::points2d, kinelab::Multiplicity::one,
                     "the camera's body-part image coordinates (px, top-left origin)"}},
        .params = {ParamSpec::path("file", "DeepLabCut CSV of one analysed video").required(),
                   ParamSpec::string("camera", "Camera name; must match the calibration's camera name").required(),
                   ParamSpec::number("fps", "Frame rate of the video").unit("Hz").min(1e-9).required(),
                   ParamSpec::number("min_likelihood",
                                     "Detections with a likelihood under this are treated as missing")
                       .range(0.0, 1.0)
                       .def(0.6),
                   ParamSpec::string("individual",
                                     "Multi-animal files: read only this individual (landmarks are then the "
                                     "plain body-part names)")},
    };
    return info;
  }

  std::unique_ptr<kinelab::Stage> create(const kinelab::Params& params, const kinelab::StageSetup&) const override {
    kinelab_deeplabcut::ReadOptions options;
    options.camera = params.string("camera");
    if (options.camera.empty()) throw kinelab::ParamError("camera", "the camera name must not be empty");
    options.fps = params.number("fps");
    options.min_likelihood = params.number("min_likelihood");
    if (params.has("individual")) options.individual = params.string("individual");
    return std::make_unique<DeeplabcutStage>(params.path("file"), std::move(options));
  }
};

}  // namespace

KINELAB_PLUGIN(DeeplabcutPlugin)
