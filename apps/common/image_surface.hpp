#pragma once
// The drawing surface of the desktop tools: VTK's Qt widget (QVTKOpenGLNativeWidget) showing
// one RGB picture, pixel for pixel: uploaded as one texture a paint and copied into the
// frame VTK's renderer draws by one framebuffer blit of the same size (no scaling, no
// interpolation, no multisampling; under Mesa's llvmpipe a textured quad cost two to three
// times as much, docs/viewing.md "The drawing surface"). The picture is
// painted by a subclass on the CPU with the pipeline's own Context2D device
// (RasterDevice2D through kinelab_draw::RasterPainter/StickCanvas), so the screen shows the
// pixels the render plugins would save. invalidate() marks it out of date; it is painted
// once before the next frame is shown (several changes between two frames cost one paint)
// and uploaded as one texture. Mouse and key events stay Qt's (the subclass's handlers):
// VTK's interactor has no style, so it neither turns a camera nor quits on 'q'.
#include <QVTKOpenGLNativeWidget.h>

#include <memory>

#include "rgb_image.hpp"

namespace kinelab_surface {

/// The OpenGL format the surface needs (VTK's, without multisampling). Call before the
/// QApplication is made.
void use_surface_format();

/// Whether the surface can draw: an OpenGL context can be made on Qt's platform (there is
/// none with QT_QPA_PLATFORM=offscreen or minimal, where the widget would stay blank). Call
/// after the QApplication is made.
bool surface_available();

/// The error to print when it cannot, naming what to do.
const char* surface_unavailable_message();

class ImageSurface : public QVTKOpenGLNativeWidget {
  Q_OBJECT
 public:
  explicit ImageSurface(QWidget* parent = nullptr);
  ~ImageSurface() override;

  /// The picture is out of date: paint it again before the next frame is shown.
  void invalidate();
  /// The picture last painted (rows from the top), what the widget shows.
  const kinelab_draw::RgbImage& painted() const { return *painted_; }

 protected:
  /// Paints the picture at `width_px` x `height_px` (the widget's size) and returns it; it
  /// must stay valid until the next call.
  virtual const kinelab_draw::RgbImage& paint_picture(int width_px, int height_px) = 0;
  void paintGL() override;

 private:
  struct Parts;  // the render window, renderer, the picture's texture and its copy
  static void copy_picture(Parts& p);
  std::unique_ptr<Parts> parts_;
  bool dirty_ = true;
  const kinelab_draw::RgbImage* painted_ = &kEmpty;
  static inline const kinelab_draw::RgbImage kEmpty{};
};

}  // namespace kinelab_surface
