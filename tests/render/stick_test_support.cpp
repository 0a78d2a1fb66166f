#include "stick_test_support.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

namespace stick_test {

Image read_png(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw std::runtime_error("no PNG " + file.string());
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  Image image;
  image.width = dims[0];
  image.height = dims[1];
  const int channels = data->GetNumberOfScalarComponents();
  if (channels < 3) throw std::runtime_error("PNG " + file.string() + " is not RGB");
  image.rgb.resize(static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]));
  for (int y = 0; y < dims[1]; ++y)
    for (int x = 0; x < dims[0]; ++x) {
      // VTK's row 0 is the bottom.
      const auto* p = static_cast<unsigned char*>(data->GetScalarPointer(x, dims[1] - 1 - y, 0));
      image.rgb[static_cast<std::size_t>(y * dims[0] + x)] = {p[0], p[1], p[2]};
    }
  return image;
}

bool near(const std::array<int, 3>& px, const char* hex, int tolerance) {
  const unsigned long v = std::strtoul(hex + 1, nullptr, 16);
  const int want[3] = {static_cast<int>((v >> 16) & 255), static_cast<int>((v >> 8) & 255), static_cast<int>(v & 255)};
  for (int c = 0; c < 3; ++c)
    if (std::abs(px[static_cast<std::size_t>(c)] - want[c]) > tolerance) return false;
  return true;
}

int count(const Image& image, const char* hex, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) n += near(image.at(x, y), hex) ? 1 : 0;
  return n;
}

int count_ink(const Image& image, const char* hex, double min_share, int x0, int y0, int x1, int y1) {
  const unsigned long v = std::strtoul(hex + 1, nullptr, 16);
  const double ink[3] = {static_cast<double>((v >> 16) & 255) - 255, static_cast<double>((v >> 8) & 255) - 255,
                         static_cast<double>(v & 255) - 255};  // the colour minus white
  const double norm = ink[0] * ink[0] + ink[1] * ink[1] + ink[2] * ink[2];
  int n = 0;
  for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) {
      const auto& p = image.at(x, y);
      double share = 0;  // least squares: p - white = share * (colour - white)
      for (int c = 0; c < 3; ++c) share += (p[static_cast<std::size_t>(c)] - 255) * ink[c] / norm;
      bool fits = share >= min_share;
      for (int c = 0; c < 3 && fits; ++c) fits = std::abs(p[static_cast<std::size_t>(c)] - (255 + share * ink[c])) <= 6;
      n += fits ? 1 : 0;
    }
  return n;
}

kinelab::BodyModel walker_model() {
  kinelab::BodyModel m;
  m.name = "walker";
  m.landmarks = {"head", "left_hip", "left_knee", "left_ankle", "right_hip", "right_knee", "right_ankle"};
  m.links = {{"head", "left_hip", ""},       {"head", "right_hip", ""},         {"left_hip", "right_hip", ""},
             {"left_hip", "left_knee", ""},  {"left_knee", "left_ankle", ""},   {"right_hip", "right_knee", ""},
             {"right_knee", "right_ankle", ""}};
  return m;
}

kinelab::Points3D walker_points(int frames, double fps) {
  kinelab::Points3D p;
  p.landmarks = walker_model().landmarks;
  p.fps = fps;
  p.resize_missing(frames);
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps, x = 1.0 * t, swing = 0.3 * std::sin(2 * M_PI * t);
    const auto set = [&](const char* name, double X, double Y, double Z) {
      p.at(f, *p.landmark_index(name)) = Eigen::Vector3d(X, Y, Z);
    };
    set("head", x, 1.7, 0.0);
    for (const double side : {-1.0, 1.0}) {  // -1 left (Z < 0), +1 right
      const std::string s = side < 0 ? "left_" : "right_";
      const double sw = side * swing;
      set((s + "hip").c_str(), x, 1.0, 0.1 * side);
      set((s + "knee").c_str(), x + sw * 0.5, 0.55, 0.1 * side);
      set((s + "ankle").c_str(), x + sw, 0.1, 0.1 * side);
    }
  }
  return p;
}

}  // namespace stick_test
