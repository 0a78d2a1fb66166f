#pragma once
/// \file
/// For the desktop tools' GUI tests: how many pixels of a widget's grab differ from the
/// picture the surface painted (the CPU device's RGB image), so a test can require the
/// screen to show exactly the painted pixels.

#include <cstddef>

#include <QImage>

#include "rgb_image.hpp"

namespace kinelab::test {

/// Pixels of `shot` whose red, green or blue differ from `painted` at the same place; the
/// caller checks the sizes first.
inline long pixels_differing(const QImage& shot, const kinelab_draw::RgbImage& painted) {
  long differing = 0;
  for (int y = 0; y < shot.height(); ++y)
    for (int x = 0; x < shot.width(); ++x) {
      const unsigned char* p =
          painted.rgb.data() +
          (static_cast<std::size_t>(y) * static_cast<std::size_t>(painted.width_px) + static_cast<std::size_t>(x)) * 3;
      const QRgb c = shot.pixel(x, y);
      differing += qRed(c) != p[0] || qGreen(c) != p[1] || qBlue(c) != p[2];
    }
  return differing;
}

}  // namespace kinelab::test
