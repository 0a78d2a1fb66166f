#include "text_bitmaps.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <unordered_map>

#include <vtkFreeTypeTools.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkUnicodeString.h>

#include <kinelab/error.hpp>

namespace kinelab_draw {

namespace {

constexpr int dpi = 72;
// Distinct strings kept: a figure has a few dozen; an animation's subtitle changes every
// frame, so the cache is emptied when it reaches this (rendering one string costs ~0.1 ms).
constexpr std::size_t max_cached = 2048;

// Everything of the property that changes the rendered pixels, and the text.
std::string cache_key(vtkTextProperty* t, const std::string& text) {
  const double* c = t->GetColor();
  char head[256];
  std::snprintf(head, sizeof head, "%d|%d|%d|%d|%d|%d|%.6g|%.6g|%.6g|%.6g|%.6g|%.6g|%d|%d|%d|", t->GetFontFamily(),
                t->GetFontSize(), t->GetBold(), t->GetItalic(), t->GetJustification(), t->GetVerticalJustification(),
                c[0], c[1], c[2], t->GetOpacity(), t->GetOrientation(), t->GetLineSpacing(), t->GetShadow(),
                t->GetFrame(), static_cast<int>(t->GetBackgroundOpacity() * 1000));
  std::string key(head);
  if (t->GetFontFile()) key += t->GetFontFile();
  key += '|';
  key += text;
  return key;
}

std::shared_ptr<TextBitmap> render(vtkTextProperty* t, const std::string& text) {
  auto bitmap = std::make_shared<TextBitmap>();
  vtkNew<vtkImageData> image;
  int dims[2] = {0, 0};
  vtkFreeTypeTools* freetype = vtkFreeTypeTools::GetInstance();
  if (!freetype) throw kinelab::DataError("VTK's FreeType tools are not available: cannot draw text");
  // The vtkUnicodeString overload: the std::string one of VTK 9.1 renders the bytes of UTF-8
  // text one by one and drops every non-ASCII character (φ, θ, °, –).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
  const bool rendered = freetype->RenderString(t, vtkUnicodeString::from_utf8(text), dpi, image, dims);
#pragma GCC diagnostic pop
  if (!rendered || dims[0] <= 0 || dims[1] <= 0) return bitmap;
  if (image->GetNumberOfScalarComponents() != 4 || image->GetScalarType() != VTK_UNSIGNED_CHAR)
    throw kinelab::DataError("VTK's FreeType tools rendered '" + text + "' in an unexpected pixel format");
  const int* ext = image->GetExtent();
  const int image_w = ext[1] - ext[0] + 1;
  bitmap->width_px = std::min(dims[0], image_w);
  bitmap->height_px = std::min(dims[1], ext[3] - ext[2] + 1);
  bitmap->rgba.resize(static_cast<std::size_t>(bitmap->width_px) * static_cast<std::size_t>(bitmap->height_px) * 4);
  const auto* src = static_cast<const unsigned char*>(image->GetScalarPointer(ext[0], ext[2], ext[4]));
  for (int y = 0; y < bitmap->height_px; ++y)
    std::memcpy(bitmap->rgba.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(bitmap->width_px) * 4,
                src + static_cast<std::size_t>(y) * static_cast<std::size_t>(image_w) * 4,
                static_cast<std::size_t>(bitmap->width_px) * 4);
  return bitmap;
}

}  // namespace

std::shared_ptr<const TextBitmap> text_bitmap(vtkTextProperty* property, const std::string& text) {
  static std::mutex mutex;  // FreeType's face cache and this map are shared by every device
  static std::unordered_map<std::string, std::shared_ptr<const TextBitmap>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  std::string key = cache_key(property, text);
  if (const auto found = cache.find(key); found != cache.end()) return found->second;
  if (cache.size() >= max_cached) cache.clear();
  std::shared_ptr<const TextBitmap> bitmap = render(property, text);
  cache.emplace(std::move(key), bitmap);
  return bitmap;
}

void align_text(const vtkTextProperty* property, int width_px, int height_px, float& x, float& y) {
  auto* t = const_cast<vtkTextProperty*>(property);  // VTK's getters are not const
  x = std::floor(x);
  y = std::floor(y);
  const float w = static_cast<float>(width_px), h = static_cast<float>(height_px);
  const float half_w = std::floor(w / 2), half_h = std::floor(h / 2);
  const int hj = t->GetJustification(), vj = t->GetVerticalJustification();
  double angle = std::fmod(t->GetOrientation(), 360.0);
  if (angle < 0) angle += 360;
  const auto near = [&](double a) { return std::fabs(angle - a) < 1e-4; };
  if (near(90)) {  // the text runs up: its width is along y, its top faces -x
    y -= hj == VTK_TEXT_CENTERED ? half_h : hj == VTK_TEXT_RIGHT ? h : 0;
    x -= vj == VTK_TEXT_CENTERED ? half_w : vj == VTK_TEXT_BOTTOM ? w : 0;
  } else if (near(180)) {
    x -= hj == VTK_TEXT_CENTERED ? half_w : hj == VTK_TEXT_LEFT ? w : 0;
    y -= vj == VTK_TEXT_CENTERED ? half_h : vj == VTK_TEXT_BOTTOM ? h : 0;
  } else if (near(270)) {
    y -= hj == VTK_TEXT_CENTERED ? half_h : hj == VTK_TEXT_RIGHT ? h : 0;
    x -= vj == VTK_TEXT_CENTERED ? half_w : vj == VTK_TEXT_TOP ? w : 0;
  } else {
    x -= hj == VTK_TEXT_CENTERED ? half_w : hj == VTK_TEXT_RIGHT ? w : 0;
    y -= vj == VTK_TEXT_CENTERED ? half_h : vj == VTK_TEXT_TOP ? h : 0;
  }
}

void blit_text(RgbImage& image, const TextBitmap& bitmap, int x, int y, const PixelBox& clip) {
  const int x0 = std::max(x, clip.x0), x1 = std::min(x + bitmap.width_px, clip.x1);
  const int y0 = std::max(y, clip.y0), y1 = std::min(y + bitmap.height_px, clip.y1);
  for (int row = y0; row < y1; ++row) {
    const unsigned char* src = bitmap.rgba.data() + (static_cast<std::size_t>(row - y) * static_cast<std::size_t>(bitmap.width_px) +
                                                     static_cast<std::size_t>(x0 - x)) * 4;
    unsigned char* dst = image.rgb.data() + (static_cast<std::size_t>(image.height_px - 1 - row) *
                                                 static_cast<std::size_t>(image.width_px) + static_cast<std::size_t>(x0)) * 3;
    for (int i = x0; i < x1; ++i, src += 4, dst += 3) {
      if (src[3] == 0) continue;
      const float k = src[3] / 255.0f;
      for (int ch = 0; ch < 3; ++ch) dst[ch] = static_cast<unsigned char>(dst[ch] + (src[ch] - dst[ch]) * k + 0.5f);
    }
  }
}

}  // namespace kinelab_draw
