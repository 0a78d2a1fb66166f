#pragma once
// Text for the CPU rasteriser: a string in a text property rendered by FreeType through
// VTK's vtkFreeTypeTools (the glyphs VTK's OpenGL device textures onto its quads), kept in a
// process-wide cache keyed by the string and every property that changes its pixels (tick
// labels repeat in every frame), placed by VTK's justification rules and alpha-blended.
#include <memory>
#include <string>
#include <vector>

#include "coverage_raster.hpp"
#include "rgb_image.hpp"

class vtkTextProperty;

namespace kinelab_draw {

/// One rendered string: RGBA, rows from the BOTTOM, the text's own colour with the glyphs'
/// coverage (times the property's opacity) as alpha.
struct TextBitmap {
  int width_px = 0, height_px = 0;
  std::vector<unsigned char> rgba;  ///< width_px * height_px * 4
};

/// `text` in `property` at 72 dpi (VTK's default window DPI), from the cache or rendered
/// now. An empty bitmap (0 x 0) when FreeType renders nothing (an empty string).
std::shared_ptr<const TextBitmap> text_bitmap(vtkTextProperty* property, const std::string& text);

/// Where a bitmap of `width_px` x `height_px` starts (its bottom-left pixel, y up) for
/// the anchor (x, y), as vtkOpenGLContextDevice2D::AlignText places it: the anchor rounded
/// down, then moved by the property's justification; text turned 90, 180 or 270 degrees
/// justifies along its own axes. Other angles align as 0.
void align_text(const vtkTextProperty* property, int width_px, int height_px, float& x, float& y);

/// Blends `bitmap` into `image` with its bottom-left pixel at (x, y) (y up), only inside `clip`.
void blit_text(RgbImage& image, const TextBitmap& bitmap, int x, int y, const PixelBox& clip);

}  // namespace kinelab_draw
