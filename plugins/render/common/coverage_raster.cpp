#include "coverage_raster.hpp"

#include <algorithm>
#include <cmath>

namespace kinelab_draw {

namespace {

// The integral of clamp(t, 0, 1) dt from 0 to v: the area a pixel-wide ramp has accumulated at v.
double ramp_area(double v) {
  if (v <= 0) return 0;
  if (v >= 1) return v - 0.5;
  return 0.5 * v * v;
}

}  // namespace

CoverageRaster::CoverageRaster(int width_px, int height_px)
    : width_(std::max(width_px, 0)),
      height_(std::max(height_px, 0)),
      stride_(width_ + 2),
      clip_{0, 0, width_, height_},
      cells_(static_cast<std::size_t>(stride_) * static_cast<std::size_t>(height_), 0.0f),
      row_lo_(static_cast<std::size_t>(height_), stride_),
      row_hi_(static_cast<std::size_t>(height_), -1) {}

void CoverageRaster::set_clip(PixelBox box) {
  clip_ = {std::clamp(box.x0, 0, width_), std::clamp(box.y0, 0, height_), std::clamp(box.x1, 0, width_),
           std::clamp(box.y1, 0, height_)};
}

void CoverageRaster::add_polygon(const double* xy, int n) {
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    add_edge(xy[2 * i], xy[2 * i + 1], xy[2 * j], xy[2 * j + 1]);
  }
}

// Left of the clip box an edge acts on the visible pixels as if it ran along the box's left
// side (every visible pixel is right of it either way); right of the box it covers nothing
// visible, so it runs along the right side. The edge is cut where it crosses those sides
// and each piece outside is moved onto its side.
void CoverageRaster::add_edge(double x0, double y0, double x1, double y1) {
  if (clip_.empty() || y0 == y1 || !std::isfinite(x0 + y0 + x1 + y1)) return;
  const double xl = clip_.x0, xr = clip_.x1;
  double ts[4] = {0, 1, 1, 1};
  int n = 1;
  for (const double side : {xl, xr})
    if ((x0 - side) * (x1 - side) < 0) ts[n++] = (side - x0) / (x1 - x0);
  if (n == 3 && ts[2] < ts[1]) std::swap(ts[1], ts[2]);
  ts[n] = 1;
  for (int k = 0; k < n; ++k) {
    const double ta = ts[k], tb = ts[k + 1];
    if (tb <= ta) continue;
    double xa = x0 + (x1 - x0) * ta, xb = x0 + (x1 - x0) * tb;
    const double ya = y0 + (y1 - y0) * ta, yb = y0 + (y1 - y0) * tb;
    const double mid = 0.5 * (xa + xb);
    if (mid <= xl) xa = xb = xl;
    else if (mid >= xr) xa = xb = xr;
    else {
      xa = std::clamp(xa, xl, xr);
      xb = std::clamp(xb, xl, xr);
    }
    add_clipped_edge(xa, ya, xb, yb);
  }
}

// Splits the edge into its pieces in each pixel row inside the clip box.
void CoverageRaster::add_clipped_edge(double x0, double y0, double x1, double y1) {
  const double dir = y1 > y0 ? 1.0 : -1.0;
  if (y1 < y0) {
    std::swap(x0, x1);
    std::swap(y0, y1);
  }
  const double lo = std::max(y0, static_cast<double>(clip_.y0)), hi = std::min(y1, static_cast<double>(clip_.y1));
  if (hi <= lo) return;
  const double dxdy = (x1 - x0) / (y1 - y0);
  const int first = static_cast<int>(std::floor(lo)), last = static_cast<int>(std::ceil(hi)) - 1;
  for (int row = first; row <= last; ++row) {
    const double ya = std::max(lo, static_cast<double>(row)), yb = std::min(hi, static_cast<double>(row + 1));
    if (yb <= ya) continue;
    add_row_piece(row, x0 + (ya - y0) * dxdy, x0 + (yb - y0) * dxdy, dir * (yb - ya));
  }
}

// The piece spans x from xa to xb and dy of the row's height. Pixel i's share of the area
// right of the piece is dy times A_i, the mean over the piece of clamp(i + 1 - x, 0, 1);
// the cells hold the differences A_i - A_(i-1), so the running sum along the row gives it.
void CoverageRaster::add_row_piece(int row, double xa, double xb, double dy) {
  const double xmin = std::min(xa, xb), xmax = std::max(xa, xb), span = xmax - xmin;
  const int i0 = static_cast<int>(std::floor(xmin)), i1 = std::min(static_cast<int>(std::floor(xmax)), width_);
  float* cells = cells_.data() + static_cast<std::size_t>(row) * static_cast<std::size_t>(stride_);
  double previous = 0;
  for (int i = i0; i <= i1; ++i) {
    const double a = span < 1e-9 ? std::clamp(i + 1 - 0.5 * (xmin + xmax), 0.0, 1.0)
                                 : (ramp_area(i + 1 - xmin) - ramp_area(i + 1 - xmax)) / span;
    cells[i] += static_cast<float>(dy * (a - previous));
    previous = a;
  }
  cells[i1 + 1] += static_cast<float>(dy * (1 - previous));
  row_lo_[static_cast<std::size_t>(row)] = std::min(row_lo_[static_cast<std::size_t>(row)], i0);
  row_hi_[static_cast<std::size_t>(row)] = std::max(row_hi_[static_cast<std::size_t>(row)], i1 + 1);
  if (rows_hi_ < rows_lo_) rows_lo_ = rows_hi_ = row;
  rows_lo_ = std::min(rows_lo_, row);
  rows_hi_ = std::max(rows_hi_, row);
}

void CoverageRaster::fill(RgbImage& image, Rgba colour, bool antialias) {
  const float alpha = colour.a / 255.0f;
  const float src[3] = {static_cast<float>(colour.r), static_cast<float>(colour.g), static_cast<float>(colour.b)};
  for (int row = rows_lo_; row <= rows_hi_; ++row) {
    const auto r = static_cast<std::size_t>(row);
    const int lo = row_lo_[r], hi = row_hi_[r];
    row_lo_[r] = stride_;
    row_hi_[r] = -1;
    if (lo > hi) continue;
    float* cells = cells_.data() + r * static_cast<std::size_t>(stride_);
    unsigned char* px = image.rgb.data() + (static_cast<std::size_t>(height_ - 1 - row) * static_cast<std::size_t>(width_)) * 3;
    float sum = 0;
    for (int i = lo; i <= hi; ++i) {
      sum += cells[i];
      cells[i] = 0;
      if (i >= clip_.x1) continue;
      float c = std::min(1.0f, std::fabs(sum));
      if (!antialias) c = c >= 0.5f ? 1.0f : 0.0f;
      if (c < 1e-4f) continue;
      const float k = c * alpha;
      unsigned char* p = px + static_cast<std::size_t>(i) * 3;
      for (int ch = 0; ch < 3; ++ch) p[ch] = static_cast<unsigned char>(p[ch] + (src[ch] - p[ch]) * k + 0.5f);  // in [0, 255.5)
    }
  }
  rows_lo_ = 0;
  rows_hi_ = -1;
}

}  // namespace kinelab_draw
