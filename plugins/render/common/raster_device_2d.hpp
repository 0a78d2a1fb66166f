#pragma once
// A vtkContextDevice2D that draws on the CPU into an RgbImage: the Context2D painting code
// (StickItem, FourPaneItem, ...) runs unchanged, without an OpenGL window or an X server.
// Lines of any width (butt caps, as VTK's OpenGL device draws them), filled quads, polygons,
// ellipses, wedges and arcs with exact-area antialiased edges (coverage_raster.hpp) and
// alpha blending; text by FreeType through VTK (text_bitmaps.hpp), justified and turned as
// VTK's OpenGL device does. What the stock renderers do not use (images, sprites, poly data,
// math text, per-vertex colours, dashed pens, markers other than circles and squares) throws
// kinelab::DataError naming it rather than drawing nothing.
#include <array>
#include <memory>
#include <vector>

#include <vtkContextDevice2D.h>

#include "coverage_raster.hpp"
#include "rgb_image.hpp"

namespace kinelab_draw {

class RasterDevice2D final : public vtkContextDevice2D {
 public:
  static RasterDevice2D* New();
  vtkTypeMacro(RasterDevice2D, vtkContextDevice2D)

  /// Draws into `image` from now on (it must outlive the drawing; its size is the device's).
  /// `antialias` false: every pixel fully one colour (at least half covered) or untouched.
  void set_target(RgbImage* image, bool antialias);
  /// Fills the target with white and resets the matrix and clipping.
  void clear_white();

  void DrawPoly(float* points, int n, unsigned char* colors = nullptr, int nc_comps = 0) override;
  void DrawLines(float* f, int n, unsigned char* colors = nullptr, int nc_comps = 0) override;
  void DrawPoints(float* points, int n, unsigned char* colors = nullptr, int nc_comps = 0) override;
  void DrawPointSprites(vtkImageData* sprite, float* points, int n, unsigned char* colors = nullptr,
                        int nc_comps = 0) override;
  void DrawMarkers(int shape, bool highlight, float* points, int n, unsigned char* colors = nullptr,
                   int nc_comps = 0) override;
  void DrawQuad(float* points, int n) override;
  void DrawQuadStrip(float* points, int n) override;
  void DrawPolygon(float* points, int n) override;
  void DrawColoredPolygon(float* points, int n, unsigned char* colors = nullptr, int nc_comps = 0) override;
  void DrawEllipseWedge(float x, float y, float outRx, float outRy, float inRx, float inRy, float startAngle,
                        float stopAngle) override;
  void DrawEllipticArc(float x, float y, float rX, float rY, float startAngle, float stopAngle) override;
  void DrawString(float* point, const vtkStdString& string) override;
  void ComputeStringBounds(const vtkStdString& string, float bounds[4]) override;
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
  void DrawString(float* point, const vtkUnicodeString& string) override;
  void ComputeStringBounds(const vtkUnicodeString& string, float bounds[4]) override;
#pragma GCC diagnostic pop
  void ComputeJustifiedStringBounds(const char* string, float bounds[4]) override;
  void DrawMathTextString(float* point, const vtkStdString& string) override;
  bool MathTextIsSupported() override { return false; }
  void DrawImage(float p[2], float scale, vtkImageData* image) override;
  void DrawImage(const vtkRectf& pos, vtkImageData* image) override;
  void DrawPolyData(float p[2], float scale, vtkPolyData* polyData, vtkUnsignedCharArray* colors,
                    int scalarMode) override;
  void SetColor4(unsigned char color[4]) override;
  void SetTexture(vtkImageData* image, int properties) override;
  void SetPointSize(float size) override;
  void SetLineWidth(float width) override;
  void SetLineType(int type) override;
  void SetMatrix(vtkMatrix3x3* m) override;
  void GetMatrix(vtkMatrix3x3* m) override;
  void MultiplyMatrix(vtkMatrix3x3* m) override;
  void PushMatrix() override;
  void PopMatrix() override;
  void SetClipping(int* x) override;
  void EnableClipping(bool enable) override;

 protected:
  RasterDevice2D();
  ~RasterDevice2D() override;

 private:
  using Matrix = std::array<double, 9>;  // row-major 3 x 3, as vtkMatrix3x3
  // Points after the matrix, as doubles.
  const std::vector<double>& transformed(const float* points, int n);
  void fill_path(Rgba colour);  // the raster's path in `colour`
  void stroke_segments(const std::vector<double>& xy, bool closed, bool pairs);  // with the pen
  bool pen_draws() const;
  Rgba pen_colour() const;
  Rgba brush_colour() const;
  void require_target() const;

  RgbImage* image_ = nullptr;
  bool antialias_ = true;
  std::unique_ptr<CoverageRaster> raster_;
  int raster_width_ = 0, raster_height_ = 0;
  float point_size_ = 1;
  Matrix matrix_{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::vector<Matrix> stack_;
  PixelBox clip_box_;
  bool clipping_ = false;
  std::vector<double> xy_, arc_;
};

}  // namespace kinelab_draw
