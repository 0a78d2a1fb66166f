#include "context_output.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include <png.h>
#include <zlib.h>

#include <vtkContextActor.h>
#include <vtkContextItem.h>
#include <vtkContextScene.h>
#include <vtkGL2PSExporter.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <kinelab/error.hpp>

#include "raster_painter.hpp"

namespace kinelab_draw {

namespace {

// What `window` shows (rendered) as RGB rows from the top.
void read_window_rgb(vtkRenderWindow* window, int width_px, int height_px, RgbImage& out) {
  vtkNew<vtkUnsignedCharArray> pixels;
  // The back buffer, where Render() drew (multisampling resolved by VTK); rows from the bottom.
  if (window->GetPixelData(0, 0, width_px - 1, height_px - 1, 0, pixels) == VTK_ERROR ||
      pixels->GetNumberOfTuples() != static_cast<vtkIdType>(width_px) * height_px)
    throw kinelab::DataError("VTK could not read back the rendered pixels");
  out.width_px = width_px;
  out.height_px = height_px;
  out.rgb.resize(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) * 3);
  const std::size_t row = static_cast<std::size_t>(width_px) * 3;
  const unsigned char* src = pixels->GetPointer(0);
  for (int y = 0; y < height_px; ++y)
    std::memcpy(out.rgb.data() + static_cast<std::size_t>(y) * row, src + static_cast<std::size_t>(height_px - 1 - y) * row,
                row);
}

}  // namespace

void write_window_png(vtkRenderWindow* window, const std::filesystem::path& png_path) {
  const int* size = window->GetSize();
  RgbImage image;
  read_window_rgb(window, size[0], size[1], image);
  write_rgb_png(image, png_path);
}

// gl2ps writes <prefix>.svg or <prefix>.pdf: export beside the target, then move it there.
void write_window_svg(vtkRenderWindow* window, const std::filesystem::path& svg_path, const std::string& title,
                      VectorFormat format) {
  const std::filesystem::path prefix = svg_path.string() + ".gl2ps";
  const char* extension = format == VectorFormat::pdf ? ".pdf" : ".svg";
  vtkNew<vtkGL2PSExporter> svg;
  svg->SetRenderWindow(window);
  // PDF: VTK's OpenGL2 exporter rasterises the window's 3D layer into a background image,
  // which gl2ps's SVG drops and its PDF keeps; these pictures have no 3D props, so in the
  // PDF that image is blank white under the vector lines and text.
  if (format == VectorFormat::pdf)
    svg->SetFileFormatToPDF();
  else
    svg->SetFileFormatToSVG();
  svg->SetFilePrefix(prefix.c_str());
  svg->CompressOff();
  svg->TextAsPathOff();
  svg->SetTitle(title.c_str());
  svg->Write();
  std::error_code ec;
  std::filesystem::rename(prefix.string() + extension, svg_path, ec);
  if (ec)
    throw kinelab::DataError(std::string("VTK's gl2ps exporter wrote no ") + (format == VectorFormat::pdf ? "PDF" : "SVG") +
                             " for " + svg_path.string() + ": " + ec.message());
}

struct ContextWindow::Parts {
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkContextActor> actor;
  vtkNew<vtkRenderWindow> window;
  int width_px = 0, height_px = 0;
};

ContextWindow::ContextWindow(vtkContextItem* item, int width_px, int height_px, int multisamples) : parts_(std::make_unique<Parts>()) {
  parts_->width_px = width_px;
  parts_->height_px = height_px;
  parts_->renderer->SetBackground(1.0, 1.0, 1.0);
  parts_->actor->GetScene()->AddItem(item);
  parts_->actor->GetScene()->SetRenderer(parts_->renderer);
  parts_->renderer->AddActor(parts_->actor);
  parts_->window->SetOffScreenRendering(1);
  parts_->window->SetMultiSamples(multisamples);
  parts_->window->SetSize(width_px, height_px);
  parts_->window->AddRenderer(parts_->renderer);
}

ContextWindow::~ContextWindow() = default;

void ContextWindow::render() { parts_->window->Render(); }

vtkRenderWindow* ContextWindow::window() const { return parts_->window; }

void ContextWindow::read_rgb(RgbImage& out) const {
  read_window_rgb(parts_->window, parts_->width_px, parts_->height_px, out);
}

namespace {

// libpng reports errors by longjmp: this function keeps only plain C data in its frame, so
// nothing with a destructor is skipped. Returns false on any error. No row filter (the
// pictures are mostly flat white, which zlib's run-length strategy packs as well as a filter
// would, much faster: an animation writes hundreds of frames).
bool write_png_rows(FILE* file, const unsigned char* rgb, int width, int height, int compression) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, info ? &info : nullptr);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_compression_level(png, compression);
  png_set_compression_strategy(png, Z_RLE);
  png_write_info(png, info);
  const std::size_t row = static_cast<std::size_t>(width) * 3;
  for (int y = 0; y < height; ++y) png_write_row(png, rgb + static_cast<std::size_t>(y) * row);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void write_rgb_png(const RgbImage& image, const std::filesystem::path& png_path, int compression) {
  FILE* file = std::fopen(png_path.c_str(), "wb");
  if (!file) throw kinelab::DataError("cannot create the PNG " + png_path.string() + ": " + std::strerror(errno));
  const bool written = write_png_rows(file, image.rgb.data(), image.width_px, image.height_px, std::clamp(compression, 0, 9));
  if (std::fclose(file) != 0 || !written) throw kinelab::DataError("could not write the PNG " + png_path.string());
}

void render_context_item(vtkContextItem* item, int width_px, int height_px, const std::filesystem::path& png_path,
                         const std::filesystem::path& svg_path, const std::string& title, VectorFormat format) {
  if (!png_path.empty()) {
    RasterPainter raster(item, width_px, height_px);
    raster.render();
    write_rgb_png(raster.image(), png_path);
  }
  if (!svg_path.empty()) {
    ContextWindow window(item, width_px, height_px);
    window.render();
    write_window_svg(window.window(), svg_path, title, format);
  }
}

}  // namespace kinelab_draw
