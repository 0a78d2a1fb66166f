#include "kinelab/data.hpp"

#include <type_traits>
#include <utility>

namespace kinelab {
namespace {

// DataKind k (k >= 1) and alternative k - 1 of Data must stay in step (append only).
template <std::size_t... I>
constexpr bool kinds_match_variant(std::index_sequence<I...>) {
  return ((static_cast<std::size_t>(
               data_kind_v<std::remove_const_t<typename std::variant_alternative_t<I, Data>::element_type>>) ==
           I + 1) &&
          ...);
}
static_assert(kinds_match_variant(std::make_index_sequence<std::variant_size_v<Data>>{}),
              "DataKind and the alternatives of Data are out of step");
static_assert(static_cast<std::size_t>(DataKind::analog) == std::variant_size_v<Data>,
              "a DataKind without a Data alternative (or the reverse)");

}  // namespace

DataKind kind_of(const Data& d) {
  if (d.valueless_by_exception()) return DataKind::invalid;
  return static_cast<DataKind>(d.index() + 1);
}

std::string_view to_string(DataKind kind) {
  switch (kind) {
    case DataKind::invalid: return "invalid";
    case DataKind::points2d: return "Points2D";
    case DataKind::points3d: return "Points3D";
    case DataKind::camera_set: return "CameraSet";
    case DataKind::series: return "Series";
    case DataKind::events: return "Events";
    case DataKind::image_sequence: return "ImageSequence";
    case DataKind::analog: return "Analog";
  }
  return "invalid";
}

}  // namespace kinelab
