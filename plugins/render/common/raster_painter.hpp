#pragma once
// Paints one Context2D item on white into RGB pixels on the CPU (RasterDevice2D): the PNG and
// raw-frame path of the stick, four-pane and animation renderers (the SVG path keeps VTK's
// OpenGL window and gl2ps: context_output.hpp).
#include <memory>

#include "rgb_image.hpp"

class vtkContextItem;

namespace kinelab_draw {

class RasterPainter {
 public:
  /// `antialias` false: no antialiasing (every pixel one colour, as multisamples 0 gave).
  RasterPainter(vtkContextItem* item, int width_px, int height_px, bool antialias = true);
  ~RasterPainter();
  RasterPainter(const RasterPainter&) = delete;
  RasterPainter& operator=(const RasterPainter&) = delete;

  /// Paints the item again (it reads its current data) on white.
  void render();
  /// The last painting, rows from the top.
  const RgbImage& image() const;

 private:
  struct Parts;  // the device, the painter and the pixels
  std::unique_ptr<Parts> parts_;
};

}  // namespace kinelab_draw
