#include "context_output.hpp"

#include <system_error>

#include <vtkContextActor.h>
#include <vtkContextItem.h>
#include <vtkContextScene.h>
#include <vtkGL2PSExporter.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <kinelab/error.hpp>

namespace kinelab_draw {

void write_window_png(vtkRenderWindow* window, const std::filesystem::path& png_path) {
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->SetInputBufferTypeToRGB();
  grab->Update();
  vtkNew<vtkPNGWriter> png;
  png->SetFileName(png_path.c_str());
  png->SetInputConnection(grab->GetOutputPort());
  png->Write();
  if (png->GetErrorCode() != 0 || !std::filesystem::exists(png_path))
    throw kinelab::DataError("VTK could not write the PNG " + png_path.string());
}

// gl2ps writes <prefix>.svg: export beside the target, then move it there.
void write_window_svg(vtkRenderWindow* window, const std::filesystem::path& svg_path, const std::string& title) {
  const std::filesystem::path prefix = svg_path.string() + ".gl2ps";
  vtkNew<vtkGL2PSExporter> svg;
  svg->SetRenderWindow(window);
  svg->SetFileFormatToSVG();
  svg->SetFilePrefix(prefix.c_str());
  svg->CompressOff();
  svg->TextAsPathOff();
  svg->SetTitle(title.c_str());
  svg->Write();
  std::error_code ec;
  std::filesystem::rename(prefix.string() + ".svg", svg_path, ec);
  if (ec) throw kinelab::DataError("VTK's gl2ps exporter wrote no SVG for " + svg_path.string() + ": " + ec.message());
}

void render_context_item(vtkContextItem* item, int width_px, int height_px, const std::filesystem::path& png_path,
                         const std::filesystem::path& svg_path, const std::string& title) {
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkContextActor> actor;
  actor->GetScene()->AddItem(item);
  actor->GetScene()->SetRenderer(renderer);
  renderer->AddActor(actor);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(8);
  window->SetSize(width_px, height_px);
  window->AddRenderer(renderer);
  window->Render();
  if (!png_path.empty()) write_window_png(window, png_path);
  if (!svg_path.empty()) write_window_svg(window, svg_path, title);
}

}  // namespace kinelab_draw
