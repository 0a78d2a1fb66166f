#include "raster_device_2d.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include <vtkBrush.h>
#include <vtkMarkerUtilities.h>
#include <vtkMatrix3x3.h>
#include <vtkObjectFactory.h>
#include <vtkPen.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkUnicodeString.h>

#include <kinelab/error.hpp>

#include "stroke_geometry.hpp"
#include "text_bitmaps.hpp"

namespace kinelab_draw {

namespace {

[[noreturn]] void unsupported(const std::string& what) {
  throw kinelab::DataError("the CPU Context2D device (RasterDevice2D) does not draw " + what +
                           "; draw it with VTK's OpenGL device instead");
}

void no_vertex_colours(const unsigned char* colors, const char* call) {
  if (colors) unsupported(std::string("per-vertex colours (") + call + ")");
}

}  // namespace

vtkStandardNewMacro(RasterDevice2D);

RasterDevice2D::RasterDevice2D() = default;
RasterDevice2D::~RasterDevice2D() = default;

void RasterDevice2D::set_target(RgbImage* image, bool antialias) {
  image_ = image;
  antialias_ = antialias;
  Geometry[0] = image ? image->width_px : 0;
  Geometry[1] = image ? image->height_px : 0;
  if (image && (!raster_ || raster_width_ != Geometry[0] || raster_height_ != Geometry[1])) {
    raster_ = std::make_unique<CoverageRaster>(Geometry[0], Geometry[1]);
    raster_width_ = Geometry[0];
    raster_height_ = Geometry[1];
  }
  clip_box_ = {0, 0, Geometry[0], Geometry[1]};
  EnableClipping(false);
}

void RasterDevice2D::clear_white() {
  require_target();
  image_->rgb.assign(static_cast<std::size_t>(Geometry[0]) * static_cast<std::size_t>(Geometry[1]) * 3, 255);
  matrix_ = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  stack_.clear();
  EnableClipping(false);
}

void RasterDevice2D::require_target() const {
  if (!image_ || !raster_) throw kinelab::DataError("RasterDevice2D: drawing before set_target() gave it an image");
}

// VTK's OpenGL device projects with glOrtho(0.5, w - 0.5, 0.5, h - 0.5): a point (x, y)
// lands half a pixel down and left of (x, y) in the window (to within x / w px), so that a
// 1 px line at an integer coordinate fills one pixel row exactly, as the painting code expects
// (grid lines at whole pixels). The same shift here. Text is placed without it, as VTK
// places its text texture at the whole pixel.
constexpr double pixel_centre_shift = 0.5;

const std::vector<double>& RasterDevice2D::transformed(const float* points, int n) {
  xy_.resize(static_cast<std::size_t>(std::max(n, 0)) * 2);
  const Matrix& m = matrix_;
  for (int i = 0; i < n; ++i) {
    const double x = points[2 * i], y = points[2 * i + 1];
    xy_[2 * static_cast<std::size_t>(i)] = m[0] * x + m[1] * y + m[2] - pixel_centre_shift;
    xy_[2 * static_cast<std::size_t>(i) + 1] = m[3] * x + m[4] * y + m[5] - pixel_centre_shift;
  }
  return xy_;
}

bool RasterDevice2D::pen_draws() const {
  switch (Pen->GetLineType()) {
    case vtkPen::NO_PEN: return false;
    case vtkPen::SOLID_LINE: return Pen->GetOpacity() > 0;
    default: unsupported("dashed or dotted lines (vtkPen line type " + std::to_string(Pen->GetLineType()) + ")");
  }
}

Rgba RasterDevice2D::pen_colour() const {
  const unsigned char* c = Pen->GetColor();
  return {c[0], c[1], c[2], c[3]};
}

Rgba RasterDevice2D::brush_colour() const {
  const unsigned char* c = Brush->GetColor();
  return {c[0], c[1], c[2], c[3]};
}

void RasterDevice2D::fill_path(Rgba colour) { raster_->fill(*image_, colour, antialias_); }

// Every segment of the path in one fill: where two overlap (a polyline's joins) the pixel is
// covered once, not blended twice.
void RasterDevice2D::stroke_segments(const std::vector<double>& xy, bool closed, bool pairs) {
  const int n = static_cast<int>(xy.size() / 2);
  const double w = std::max(1.0f, Pen->GetWidth());  // OpenGL draws thinner lines 1 px wide
  const auto seg = [&](int a, int b) { add_segment(*raster_, xy[2 * a], xy[2 * a + 1], xy[2 * b], xy[2 * b + 1], w); };
  if (pairs) {
    for (int i = 0; i + 1 < n; i += 2) seg(i, i + 1);
  } else {
    for (int i = 0; i + 1 < n; ++i) seg(i, i + 1);
    if (closed && n > 2) seg(n - 1, 0);
  }
  fill_path(pen_colour());
}

void RasterDevice2D::DrawPoly(float* points, int n, unsigned char* colors, int) {
  require_target();
  no_vertex_colours(colors, "DrawPoly");
  if (n < 2 || !pen_draws()) return;
  stroke_segments(transformed(points, n), false, false);
}

void RasterDevice2D::DrawLines(float* f, int n, unsigned char* colors, int) {
  require_target();
  no_vertex_colours(colors, "DrawLines");
  if (n < 2 || !pen_draws()) return;
  stroke_segments(transformed(f, n), false, true);
}

// Points as discs of the point size in the pen's colour.
void RasterDevice2D::DrawPoints(float* points, int n, unsigned char* colors, int) {
  require_target();
  no_vertex_colours(colors, "DrawPoints");
  if (n < 1 || Pen->GetLineType() == vtkPen::NO_PEN) return;
  const std::vector<double> xy = transformed(points, n);
  const double r = std::max(1.0f, point_size_) / 2;
  for (int i = 0; i < n; ++i) {
    arc_.clear();
    arc_points(xy[2 * static_cast<std::size_t>(i)], xy[2 * static_cast<std::size_t>(i) + 1], r, r, 0, 360, arc_);
    raster_->add_polygon(arc_.data(), static_cast<int>(arc_.size() / 2));
  }
  fill_path(pen_colour());
}

void RasterDevice2D::DrawPointSprites(vtkImageData*, float*, int, unsigned char*, int) { unsupported("point sprites"); }

void RasterDevice2D::DrawMarkers(int shape, bool, float* points, int n, unsigned char* colors, int) {
  require_target();
  no_vertex_colours(colors, "DrawMarkers");
  if (shape != VTK_MARKER_CIRCLE && shape != VTK_MARKER_SQUARE)
    unsupported("markers other than circles and squares (marker shape " + std::to_string(shape) + ")");
  const std::vector<double> xy = transformed(points, n);
  const double r = point_size_ / 2;
  for (int i = 0; i < n; ++i) {
    const double x = xy[2 * static_cast<std::size_t>(i)], y = xy[2 * static_cast<std::size_t>(i) + 1];
    arc_.clear();
    if (shape == VTK_MARKER_CIRCLE) arc_points(x, y, r, r, 0, 360, arc_);
    else arc_ = {x - r, y - r, x + r, y - r, x + r, y + r, x - r, y + r};
    raster_->add_polygon(arc_.data(), static_cast<int>(arc_.size() / 2));
  }
  fill_path(pen_colour());
}

// Quads of four points each, filled with the brush.
void RasterDevice2D::DrawQuad(float* points, int n) {
  require_target();
  if (n < 4) return;
  const std::vector<double>& xy = transformed(points, n);
  for (int q = 0; q + 3 < n; q += 4) raster_->add_polygon(xy.data() + 2 * q, 4);
  fill_path(brush_colour());
}

// Points 0 1 2 3 ... as quads (0 1 3 2), (2 3 5 4), ... filled with the brush.
void RasterDevice2D::DrawQuadStrip(float* points, int n) {
  require_target();
  const std::vector<double>& xy = transformed(points, n);
  for (int i = 0; i + 3 < n; i += 2) {
    const double q[8] = {xy[2 * i], xy[2 * i + 1], xy[2 * i + 2], xy[2 * i + 3],
                         xy[2 * i + 6], xy[2 * i + 7], xy[2 * i + 4], xy[2 * i + 5]};
    raster_->add_polygon(q, 4);
  }
  fill_path(brush_colour());
}

void RasterDevice2D::DrawPolygon(float* points, int n) { DrawColoredPolygon(points, n, nullptr, 0); }

void RasterDevice2D::DrawColoredPolygon(float* points, int n, unsigned char* colors, int) {
  require_target();
  no_vertex_colours(colors, "DrawColoredPolygon");
  if (n < 3) return;
  raster_->add_polygon(transformed(points, n).data(), n);
  fill_path(brush_colour());
}

// The region between the outer and the inner ellipse from startAngle to stopAngle, with the brush.
void RasterDevice2D::DrawEllipseWedge(float x, float y, float outRx, float outRy, float inRx, float inRy,
                                      float startAngle, float stopAngle) {
  require_target();
  if (outRx <= 0 || outRy <= 0) return;
  arc_.clear();
  arc_points(x, y, outRx, outRy, startAngle, stopAngle, arc_);
  std::vector<double> inner;
  if (inRx > 0 && inRy > 0) arc_points(x, y, inRx, inRy, startAngle, stopAngle, inner);
  else inner = {static_cast<double>(x), static_cast<double>(y)};
  for (std::size_t k = inner.size(); k >= 2; k -= 2) {  // the inner arc backwards
    arc_.push_back(inner[k - 2]);
    arc_.push_back(inner[k - 1]);
  }
  std::vector<float> local(arc_.begin(), arc_.end());
  raster_->add_polygon(transformed(local.data(), static_cast<int>(local.size() / 2)).data(),
                       static_cast<int>(local.size() / 2));
  fill_path(brush_colour());
}

// Filled with the brush (the chord closes a partial arc), outlined with the pen, as VTK's
// OpenGL device does. A full ellipse's outline is the ring between the ellipses half the
// pen's width outside and inside it.
void RasterDevice2D::DrawEllipticArc(float x, float y, float rX, float rY, float startAngle, float stopAngle) {
  require_target();
  if (rX <= 0 && rY <= 0) return;
  const auto add_local = [&](const std::vector<double>& pts) {
    std::vector<float> local(pts.begin(), pts.end());
    const int n = static_cast<int>(local.size() / 2);
    raster_->add_polygon(transformed(local.data(), n).data(), n);
  };
  arc_.clear();
  arc_points(x, y, rX, rY, startAngle, stopAngle, arc_);
  if (Brush->GetOpacity() > 0) {
    add_local(arc_);
    fill_path(brush_colour());
  }
  if (!pen_draws()) return;
  const bool full = std::fabs(stopAngle - startAngle) >= 360 - 1e-3;
  if (!full) {
    std::vector<float> local(arc_.begin(), arc_.end());
    stroke_segments(transformed(local.data(), static_cast<int>(local.size() / 2)), false, false);
    return;
  }
  const double h = std::max(1.0f, Pen->GetWidth()) / 2;
  std::vector<double> outer, inner;
  arc_points(x, y, rX + h, rY + h, 0, 360, outer);
  add_local(outer);
  if (rX > h && rY > h) {
    arc_points(x, y, rX - h, rY - h, 360, 0, inner);  // clockwise: subtracts
    add_local(inner);
  }
  fill_path(pen_colour());
}

void RasterDevice2D::DrawString(float* point, const vtkStdString& string) {
  require_target();
  if (string.empty()) return;
  const auto bitmap = text_bitmap(TextProp, string);
  if (bitmap->width_px == 0) return;
  const double* m = matrix_.data();
  float x = static_cast<float>(m[0] * point[0] + m[1] * point[1] + m[2]);
  float y = static_cast<float>(m[3] * point[0] + m[4] * point[1] + m[5]);
  align_text(TextProp, bitmap->width_px, bitmap->height_px, x, y);
  blit_text(*image_, *bitmap, static_cast<int>(x), static_cast<int>(y), raster_->clip());
}

// {0, 0, width, height} of the rendered string, as VTK's OpenGL device gives them.
void RasterDevice2D::ComputeStringBounds(const vtkStdString& string, float bounds[4]) {
  const auto bitmap = text_bitmap(TextProp, string);
  bounds[0] = bounds[1] = 0;
  bounds[2] = static_cast<float>(bitmap->width_px);
  bounds[3] = static_cast<float>(bitmap->height_px);
}

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
void RasterDevice2D::DrawString(float* point, const vtkUnicodeString& string) { DrawString(point, vtkStdString(string.utf8_str())); }
void RasterDevice2D::ComputeStringBounds(const vtkUnicodeString& string, float bounds[4]) {
  ComputeStringBounds(vtkStdString(string.utf8_str()), bounds);
}
#pragma GCC diagnostic pop

// The bounds moved by the justification: {dx, dy, width, height} from the anchor.
void RasterDevice2D::ComputeJustifiedStringBounds(const char* string, float bounds[4]) {
  ComputeStringBounds(vtkStdString(string ? string : ""), bounds);
  float x = 0, y = 0;
  align_text(TextProp, static_cast<int>(bounds[2]), static_cast<int>(bounds[3]), x, y);
  bounds[0] = x;
  bounds[1] = y;
}

void RasterDevice2D::DrawMathTextString(float*, const vtkStdString&) { unsupported("math text"); }
void RasterDevice2D::DrawImage(float*, float, vtkImageData*) { unsupported("images"); }
void RasterDevice2D::DrawImage(const vtkRectf&, vtkImageData*) { unsupported("images"); }
void RasterDevice2D::DrawPolyData(float*, float, vtkPolyData*, vtkUnsignedCharArray*, int) { unsupported("poly data"); }

void RasterDevice2D::SetColor4(unsigned char color[4]) { Pen->SetColor(color); }

void RasterDevice2D::SetTexture(vtkImageData* image, int) {
  if (image) unsupported("textured fills");
}

void RasterDevice2D::SetPointSize(float size) { point_size_ = size; }
void RasterDevice2D::SetLineWidth(float width) { Pen->SetWidth(width); }
void RasterDevice2D::SetLineType(int type) { Pen->SetLineType(type); }

void RasterDevice2D::SetMatrix(vtkMatrix3x3* m) { std::memcpy(matrix_.data(), m->GetData(), sizeof(double) * 9); }
void RasterDevice2D::GetMatrix(vtkMatrix3x3* m) {
  std::memcpy(m->GetData(), matrix_.data(), sizeof(double) * 9);
  m->Modified();
}

// The current matrix times m: m applies first, as vtkOpenGLContextDevice2D concatenates.
void RasterDevice2D::MultiplyMatrix(vtkMatrix3x3* m) {
  const double* b = m->GetData();
  Matrix r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r[3 * i + j] = matrix_[3 * i] * b[j] + matrix_[3 * i + 1] * b[3 + j] + matrix_[3 * i + 2] * b[6 + j];
  matrix_ = r;
}

void RasterDevice2D::PushMatrix() { stack_.push_back(matrix_); }
void RasterDevice2D::PopMatrix() {
  if (stack_.empty()) throw kinelab::DataError("RasterDevice2D: PopMatrix without a PushMatrix");
  matrix_ = stack_.back();
  stack_.pop_back();
}

// x: left, bottom, width, height in pixels (glScissor's order).
void RasterDevice2D::SetClipping(int* x) {
  clip_box_ = {x[0], x[1], x[0] + x[2], x[1] + x[3]};
  if (clipping_ && raster_) raster_->set_clip(clip_box_);
}

void RasterDevice2D::EnableClipping(bool enable) {
  clipping_ = enable;
  if (raster_) raster_->set_clip(enable ? clip_box_ : PixelBox{0, 0, Geometry[0], Geometry[1]});
}

}  // namespace kinelab_draw
