#pragma once
// Exact-area coverage of filled paths on the CPU: the edges of closed contours (pixels, y up)
// are accumulated as signed area per pixel cell, a running sum along each row gives the
// fraction of every pixel the path covers (nonzero winding: min(1, |sum|)), and fill()
// blends a colour into an RgbImage by that fraction. Exact for straight edges (no
// supersampling): a pixel half covered gets exactly half the colour.
#include <vector>

#include "rgb_image.hpp"

namespace kinelab_draw {

/// A colour with alpha, 0..255 each.
struct Rgba {
  unsigned char r = 0, g = 0, b = 0, a = 255;
};

/// Pixels [x0, x1) x [y0, y1), y up (row 0 at the image's bottom, as Context2D counts).
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};

/// One image's coverage accumulator: add the contours of one path, then fill() it.
class CoverageRaster {
 public:
  /// For an image of `width_px` x `height_px` (allocates its accumulator once).
  CoverageRaster(int width_px, int height_px);

  /// Only pixels inside `box` (clipped to the image) are covered from now on.
  void set_clip(PixelBox box);
  const PixelBox& clip() const { return clip_; }

  /// One directed edge of a closed contour, pixels with y up. A contour's edges must close
  /// (the last ends where the first starts); contours' orientations add (nonzero rule).
  void add_edge(double x0, double y0, double x1, double y1);
  /// The closed polygon through `n` points (x, y pairs), closing edge included.
  void add_polygon(const double* xy, int n);

  /// Blends `colour` into `image` (its size is the raster's) by each pixel's coverage times
  /// the colour's alpha; with `antialias` false a pixel is covered fully when at least half
  /// of it is inside and not at all otherwise. Leaves the accumulator empty for the next path.
  void fill(RgbImage& image, Rgba colour, bool antialias);

 private:
  void add_clipped_edge(double x0, double y0, double x1, double y1);
  void add_row_piece(int row, double xa, double xb, double dy);

  int width_ = 0, height_ = 0, stride_ = 0;  // stride: width + 2 cells (a sum's last delta lands right of the image)
  PixelBox clip_;
  std::vector<float> cells_;                 // signed area deltas, rows of stride_
  std::vector<int> row_lo_, row_hi_;         // each row's touched cells [lo, hi]; lo > hi: none
  int rows_lo_ = 0, rows_hi_ = -1;           // the rows touched
};

}  // namespace kinelab_draw
