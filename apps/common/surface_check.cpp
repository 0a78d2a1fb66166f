// Apart from image_surface.cpp: Qt's OpenGL context header may not follow VTK's GL loader.
#include <QOffscreenSurface>
#include <QOpenGLContext>

#include "image_surface.hpp"

namespace kinelab_surface {

bool surface_available() {
  QOpenGLContext context;
  if (!context.create()) return false;
  QOffscreenSurface surface;
  surface.create();
  return surface.isValid() && context.makeCurrent(&surface);
}

const char* surface_unavailable_message() {
  return "no OpenGL context can be made on this display (the drawing surface is VTK's OpenGL widget; "
         "QT_QPA_PLATFORM=offscreen and minimal have none): run on a desktop, over ssh -X, or under xvfb-run";
}

}  // namespace kinelab_surface
