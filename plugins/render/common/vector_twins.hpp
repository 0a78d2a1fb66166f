#pragma once
// A picture's vector twins: <stem>.svg and <stem>.pdf beside its PNG, written as artifacts
// of the stage when asked (the renderers' `svg` and `pdf` params), and the log's words for them.
#include <filesystem>
#include <functional>
#include <string>

#include <kinelab/plugin.hpp>

#include "context_output.hpp"

namespace kinelab_draw {

/// "x.svg" / "x.pdf" beside a picture "x.png".
std::string vector_sibling(const std::string& png_file, VectorFormat format);

/// Writes <stem>.svg when `svg` and <stem>.pdf when `pdf` beside `png_file`, each drawn by
/// `draw(temporary path, format)` and described as "<kind> (SVG): <what>" / "(PDF)".
void write_vector_twins(kinelab::StageContext& ctx, const std::string& png_file, const std::string& kind,
                        const std::string& what, bool svg, bool pdf,
                        const std::function<void(const std::filesystem::path&, VectorFormat)>& draw);

/// The log's " and its SVG", " and its PDF", " and its SVG and PDF", or nothing.
std::string vector_twins_text(bool svg, bool pdf);

}  // namespace kinelab_draw
