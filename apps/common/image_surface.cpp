// VTK's OpenGL loader before any Qt header (Qt's qopengl.h includes gl.h, which glew refuses).
#include <vtk_glew.h>

#include "image_surface.hpp"

#include <QSurfaceFormat>

#include <algorithm>
#include <vector>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkCallbackCommand.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkTextureObject.h>

namespace kinelab_surface {

void use_surface_format() {
  QSurfaceFormat format = QVTKOpenGLNativeWidget::defaultFormat();
  format.setSamples(0);  // the picture is antialiased already; 1:1 pixels need no multisampling
  QSurfaceFormat::setDefaultFormat(format);
}

struct ImageSurface::Parts {
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkTextureObject> texture;           // the picture, uploaded once a paint
  vtkNew<vtkOpenGLFramebufferObject> source;  // reads the texture for the copy
  vtkNew<vtkCallbackCommand> copy;            // after the renderer: the copy into VTK's frame
  bool uploaded = false;
  std::vector<unsigned char> rows;  // the picture as RGBA, bottom row first, as a texture reads it
  int width = 0, height = 0;
};

// The picture into the frame VTK is drawing (bound for drawing at the renderer's end): the
// texture uploaded once, then one framebuffer copy of the same size, no flip, no shading
// (Mesa's llvmpipe does it as a plain memory copy; a textured quad costs it a shader run
// per pixel).
void ImageSurface::copy_picture(Parts& p) {
  if (p.width == 0 || p.height == 0) return;
  p.texture->SetContext(p.window);
  if (!p.uploaded) {
    p.texture->Create2DFromRaw(static_cast<unsigned>(p.width), static_cast<unsigned>(p.height), 4, VTK_UNSIGNED_CHAR,
                               p.rows.data());
    p.uploaded = true;
  }
  p.source->SetContext(p.window);
  vtkOpenGLState* state = p.window->GetState();
  state->PushReadFramebufferBinding();
  p.source->Bind(GL_READ_FRAMEBUFFER);
  p.source->AddColorAttachment(0, p.texture);
  p.source->ActivateReadBuffer(0);
  // The frame is the widget's size in device pixels: the same as the picture's unless the
  // screen scales (a HiDPI desktop), where the copy scales it up (nearest pixel).
  const int* frame = p.window->GetSize();
  glBlitFramebuffer(0, 0, p.width, p.height, 0, 0, frame[0], frame[1], GL_COLOR_BUFFER_BIT, GL_NEAREST);
  state->PopReadFramebufferBinding();
}

ImageSurface::ImageSurface(QWidget* parent) : QVTKOpenGLNativeWidget(parent), parts_(std::make_unique<Parts>()) {
  auto& p = *parts_;
  p.window->SetMultiSamples(0);
  p.window->AddRenderer(p.renderer);
  p.renderer->SetBackground(1, 1, 1);
  p.copy->SetClientData(&p);
  p.copy->SetCallback([](vtkObject*, unsigned long, void* parts, void*) { copy_picture(*static_cast<Parts*>(parts)); });
  p.renderer->AddObserver(vtkCommand::EndEvent, p.copy);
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
    painted_ = &picture;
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
    if (picture.width_px != p.width || picture.height_px != p.height) {
      p.width = picture.width_px;
      p.height = picture.height_px;
    }
    p.uploaded = false;
    dirty_ = false;
    p.window->Render();
  }
  QVTKOpenGLNativeWidget::paintGL();
}

}  // namespace kinelab_surface
