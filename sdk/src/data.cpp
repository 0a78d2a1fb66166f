#include "kinelab/data.hpp"

namespace kinelab {

DataKind kind_of(const Data& d) {
  switch (d.index()) {
    case 0: return DataKind::points2d;
    case 1: return DataKind::points3d;
    case 2: return DataKind::camera_set;
    case 3: return DataKind::series;
    case 4: return DataKind::events;
  }
  return DataKind::invalid;
}

std::string_view to_string(DataKind kind) {
  switch (kind) {
    case DataKind::invalid: return "invalid";
    case DataKind::points2d: return "Points2D";
    case DataKind::points3d: return "Points3D";
    case DataKind::camera_set: return "CameraSet";
    case DataKind::series: return "Series";
    case DataKind::events: return "Events";
  }
  return "invalid";
}

}  // namespace kinelab
