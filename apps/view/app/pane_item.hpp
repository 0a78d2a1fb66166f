#pragma once
// The Context2D item a viewer pane paints: render.stick's own item (kinelab_draw::stick_item:
// the pane's frame, the links by side, the highlighted links, the paths; the pane's label as
// its title) over the whole pane, then the frame's landmarks as dots. Painted on the CPU by
// the pipeline's RasterDevice2D (stick_pane.cpp) or, in the benchmark's peer, by VTK's
// OpenGL Context2D device.
#include <vtkContextItem.h>
#include <vtkSmartPointer.h>

#include "canvas_layout.hpp"
#include "pane_content.hpp"
#include "stick_canvas.hpp"

namespace kinelab_view {

class PaneItem final : public vtkContextItem {
 public:
  static PaneItem* New();
  vtkTypeMacro(PaneItem, vtkContextItem)

  /// The pane's size (the picture is the whole pane: no margins) and its text scale.
  void set_size(int width_px, int height_px);
  PaneContent content;    ///< what is drawn; fill it before each paint
  std::string label;      ///< the pane's title line

  bool Paint(vtkContext2D* painter) override;

 protected:
  PaneItem();
  ~PaneItem() override;

 private:
  kinelab_draw::CanvasLayout layout_;
  kinelab_draw::CanvasText text_;
  vtkSmartPointer<vtkContextItem> stick_;
};

}  // namespace kinelab_view
