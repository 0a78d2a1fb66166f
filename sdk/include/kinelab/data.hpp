#pragma once
/// \file
/// The values stages pass to each other. A stage receives `shared_ptr<const T>`: data is
/// shared, never copied, between stages; a stage that changes data makes a new object.

#include <memory>
#include <string_view>
#include <variant>

#include "kinelab/data/calibration.hpp"
#include "kinelab/data/points2d.hpp"
#include "kinelab/data/points3d.hpp"
#include "kinelab/data/series.hpp"
#include "kinelab/sdk_export.hpp"

namespace kinelab {

/// The kinds of data a port carries. Zero is "invalid" so a forgotten field is caught.
enum class DataKind { invalid = 0, points2d, points3d, camera_set, series, events };

/// One value flowing between stages.
using Data = std::variant<std::shared_ptr<const Points2D>, std::shared_ptr<const Points3D>,
                          std::shared_ptr<const CameraSet>, std::shared_ptr<const SeriesSet>,
                          std::shared_ptr<const EventList>>;

/// The kind held by `d`.
KINELAB_SDK_EXPORT DataKind kind_of(const Data& d);
/// Type name as users see it: "Points2D", "Points3D", "CameraSet", "Series", "Events".
KINELAB_SDK_EXPORT std::string_view to_string(DataKind kind);

/// Compile-time kind of a payload type.
template <class T> constexpr DataKind data_kind_v = DataKind::invalid;
template <> inline constexpr DataKind data_kind_v<Points2D> = DataKind::points2d;
template <> inline constexpr DataKind data_kind_v<Points3D> = DataKind::points3d;
template <> inline constexpr DataKind data_kind_v<CameraSet> = DataKind::camera_set;
template <> inline constexpr DataKind data_kind_v<SeriesSet> = DataKind::series;
template <> inline constexpr DataKind data_kind_v<EventList> = DataKind::events;

}  // namespace kinelab
