#pragma once
// What the render.stick tests share: a PNG read back as RGB pixels, colour matching, and a
// synthetic walker with a left/right body model.
#include <array>
#include <filesystem>
#include <vector>

#include <kinelab/data/body_model.hpp>
#include <kinelab/data/points3d.hpp>

namespace stick_test {

/// The renderers' side colours (body_lines.cpp): left links and events, right ones.
inline constexpr const char* left_blue = "#1f77b4";
inline constexpr const char* right_red = "#d62728";

/// An RGB image, row 0 at the TOP (as the pane's pixel y).
struct Image {
  int width = 0, height = 0;
  std::vector<std::array<int, 3>> rgb;  ///< width × height, row-major from the top
  const std::array<int, 3>& at(int x, int y) const { return rgb[static_cast<std::size_t>(y * width + x)]; }
};

/// Reads a PNG with VTK's reader; throws std::runtime_error when it cannot.
Image read_png(const std::filesystem::path& file);

/// True when `px` is within `tolerance` (per channel) of "#rrggbb".
bool near(const std::array<int, 3>& px, const char* hex, int tolerance = 40);

/// Pixels of colour `hex` in [x0, x1) × [y0, y1).
int count(const Image& image, const char* hex, int x0, int y0, int x1, int y1);

/// Pixels in [x0, x1) x [y0, y1) that are "#rrggbb" blended over white with a share of at
/// least `min_share` (0..1): an antialiased line's pixels, whose colour is share * colour +
/// (1 - share) * white, each channel within 6 of that (8-bit rounding), so other colours and
/// their blends do not count.
int count_ink(const Image& image, const char* hex, double min_share, int x0, int y0, int x1, int y1);

/// A body model: head, left_/right_ hip, knee, ankle; links of each leg and the pelvis.
kinelab::BodyModel walker_model();

/// `frames` frames at `fps` of the walker moving +X at 1 m/s from X = 0, the legs swinging.
kinelab::Points3D walker_points(int frames, double fps);

}  // namespace stick_test
