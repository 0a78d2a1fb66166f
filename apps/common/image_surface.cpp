#include "image_surface.hpp"

#include <QSurfaceFormat>

#include <algorithm>
#include <vector>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>

namespace kinelab_surface {

void use_surface_format() {
  QSurfaceFormat format = QVTKOpenGLNativeWidget::defaultFormat();
  format.setSamples(0);  // the picture is antialiased already; 1:1 pixels need no multisampling
  QSurfaceFormat::setDefaultFormat(format);
}

struct ImageSurface::Parts {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkTexture> texture;
  std::vector<unsigned char> rows;  // the picture as RGBA, bottom row first, as a texture reads it
  vtkNew<vtkImageData> image;
  vtkNew<vtkUnsignedCharArray> pixels;
  int width = 0, height = 0;
};

ImageSurface::ImageSurface(QWidget* parent) : QVTKOpenGLNativeWidget(parent), parts_(std::make_unique<Parts>()) {
  auto& p = *parts_;
  p.window->SetMultiSamples(0);
  p.window->AddRenderer(p.renderer);
  p.renderer->SetBackground(1, 1, 1);
  p.pixels->SetNumberOfComponents(4);
  p.image->GetPointData()->SetScalars(p.pixels);
  p.texture->SetInputData(p.image);
  p.texture->InterpolateOff();
  p.texture->SetColorModeToDirectScalars();
  p.renderer->SetBackgroundTexture(p.texture);
  p.renderer->TexturedBackgroundOn();
  setRenderWindow(p.window);
  p.window->GetInteractor()->SetInteractorStyle(nullptr);
  setMinimumSize(40, 30);
}

ImageSurface::~ImageSurface() = default;

void ImageSurface::invalidate() {
  dirty_ = true;
  update();
}

void ImageSurface::paintGL() {
  auto& p = *parts_;
  const int widget_w = std::max(1, width()), widget_h = std::max(1, height());
  if (dirty_ || widget_w != p.width || widget_h != p.height) {
    const kinelab_draw::RgbImage& picture = paint_picture(widget_w, widget_h);
    // Bottom row first and RGBA: the texture is uploaded as it is stored (an RGB upload
    // costs Mesa's llvmpipe a per-pixel format conversion several times this loop).
    const int w = picture.width_px, h = picture.height_px;
    p.rows.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    for (int y = 0; y < h; ++y) {
      const unsigned char* src = picture.rgb.data() + static_cast<std::size_t>(h - 1 - y) * static_cast<std::size_t>(w) * 3;
      unsigned char* dst = p.rows.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w) * 4;
      for (int x = 0; x < w; ++x, src += 3, dst += 4) {
        dst[0] = src[0];
        dst[1] = src[1];
        dst[2] = src[2];
        dst[3] = 255;
      }
    }
    p.pixels->SetVoidArray(p.rows.data(), static_cast<vtkIdType>(p.rows.size()), 1);
    p.pixels->Modified();
    if (picture.width_px != p.width || picture.height_px != p.height) {
      p.width = picture.width_px;
      p.height = picture.height_px;
      p.image->SetDimensions(p.width, p.height, 1);
    }
    p.image->Modified();
    dirty_ = false;
    p.window->Render();
  }
  QVTKOpenGLNativeWidget::paintGL();
}

}  // namespace kinelab_surface
