#include "vector_twins.hpp"

namespace kinelab_draw {

std::string vector_sibling(const std::string& png_file, VectorFormat format) {
  return png_file.substr(0, png_file.size() - 4) + (format == VectorFormat::pdf ? ".pdf" : ".svg");
}

void write_vector_twins(kinelab::StageContext& ctx, const std::string& png_file, const std::string& kind,
                        const std::string& what, bool svg, bool pdf,
                        const std::function<void(const std::filesystem::path&, VectorFormat)>& draw) {
  for (const auto& [wanted, format, label] : {std::tuple{svg, VectorFormat::svg, " (SVG): "},
                                              std::tuple{pdf, VectorFormat::pdf, " (PDF): "}})
    if (wanted)
      ctx.write_artifact_file(vector_sibling(png_file, format), kind + label + what,
                              [&](const std::filesystem::path& temp) { draw(temp, format); });
}

std::string vector_twins_text(bool svg, bool pdf) {
  if (svg && pdf) return " and its SVG and PDF";
  if (svg) return " and its SVG";
  if (pdf) return " and its PDF";
  return "";
}

}  // namespace kinelab_draw
