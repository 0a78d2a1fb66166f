#pragma once
// Draws a StickPicture with VTK's Context2D API: frame, axes, links by side, trajectories,
// titles and legend. PNG and raw RGB pixels are painted on the CPU (RasterDevice2D, no
// window); vector SVG through VTK's OpenGL window and gl2ps (an X server is needed: see
// x_display.hpp; gl2ps exports Context2D lines and text as SVG elements,
// ../shared/howto/graphics-on-this-machine.md). One canvas keeps its pixels and fonts, so an
// animation draws every frame in it.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "canvas_layout.hpp"
#include "context_output.hpp"
#include "stick_picture.hpp"

#include <vtkSmartPointer.h>

class vtkContextItem;

namespace kinelab_draw {

/// What the picture says besides its lines.
struct CanvasText {
  std::string title;     ///< top line
  std::string subtitle;  ///< second line (render.stick: window and interval; render.animation: time and frame)
  std::vector<std::string> trajectory_names;  ///< legend entries for the paths
};

/// An offscreen stick-picture canvas of one layout.
class StickCanvas {
 public:
  /// `multisamples` 0: PNG/RGB without antialiasing; any other: antialiased (exact coverage).
  explicit StickCanvas(const CanvasLayout& layout, int multisamples = 8);
  ~StickCanvas();
  StickCanvas(const StickCanvas&) = delete;
  StickCanvas& operator=(const StickCanvas&) = delete;

  /// Renders `picture` with `text` (both must live until the next draw or write).
  void draw(const StickPicture& picture, const CanvasText& text);
  /// The last drawing as a PNG / as an SVG titled by its text. Throw kinelab::DataError.
  void write_png(const std::filesystem::path& png_path) const;
  void write_svg(const std::filesystem::path& svg_path, VectorFormat format = VectorFormat::svg) const;
  /// The last drawing's pixels, rows from the top (a copy / the canvas's own, valid until
  /// the next draw: an animation passes them on without copying 2.7 MB a frame).
  void read_rgb(RgbImage& out) const;
  const RgbImage& image() const;

 private:
  struct Parts;                   // the Context2D item and its window
  std::unique_ptr<Parts> parts_;
};

/// The canvas's Context2D item alone, painting `picture` with `text` in `layout` (all three
/// read at each paint; they must outlive it): for a screen that paints it itself (the
/// desktop viewer, through a RasterPainter or a vtkContextActor).
vtkSmartPointer<vtkContextItem> stick_item(const StickPicture* picture, const CanvasLayout* layout,
                                           const CanvasText* text);

/// Renders `picture` once and writes a PNG at `png_path` and an SVG at `svg_path`, each only
/// when its path is not empty. Throws kinelab::DataError when VTK cannot write a file.
void draw_stick_picture(const StickPicture& picture, const CanvasLayout& layout, const CanvasText& text,
                        const std::filesystem::path& png_path, const std::filesystem::path& svg_path,
                        VectorFormat format = VectorFormat::svg);

}  // namespace kinelab_draw
