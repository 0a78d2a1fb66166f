#include "raster_painter.hpp"

#include <vtkContext2D.h>
#include <vtkContextItem.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include "raster_device_2d.hpp"

namespace kinelab_draw {

struct RasterPainter::Parts {
  vtkSmartPointer<vtkContextItem> item;
  vtkNew<RasterDevice2D> device;
  vtkNew<vtkContext2D> painter;
  RgbImage image;
};

RasterPainter::RasterPainter(vtkContextItem* item, int width_px, int height_px, bool antialias)
    : parts_(std::make_unique<Parts>()) {
  parts_->item = item;
  parts_->image.width_px = width_px;
  parts_->image.height_px = height_px;
  parts_->device->set_target(&parts_->image, antialias);
}

RasterPainter::~RasterPainter() = default;

void RasterPainter::render() {
  parts_->device->clear_white();
  parts_->painter->Begin(parts_->device);
  // End() even when painting throws: the painter holds a reference to the device.
  struct EndPainting {
    vtkContext2D* p;
    ~EndPainting() { p->End(); }
  } end{parts_->painter};
  parts_->item->Paint(parts_->painter);
}

const RgbImage& RasterPainter::image() const { return parts_->image; }

}  // namespace kinelab_draw
