#pragma once
/// \file
/// The values stages pass to each other. A stage receives `shared_ptr<const T>`: data is
/// shared, never copied, between stages; a stage that changes data makes a new object.
/// Every value carries a Metadata `meta` (subject, source_file, ...). The kinds and their
/// fields are listed in docs/data-kinds.md.
///
/// Adding a kind (in a new minor of the SDK, never in a patch): append its enumerator to
/// DataKind and its alternative to Data at the END, in the same position, never reorder or
/// remove; add its to_string name and data_kind_v; bump the minor. The static_asserts in
/// data.cpp check that enum and variant stay in step.

#include <memory>
#include <string_view>
#include <variant>

#include "kinelab/data/analog.hpp"
#include "kinelab/data/calibration.hpp"
#include "kinelab/data/image_sequence.hpp"
#include "kinelab/data/metadata.hpp"
#include "kinelab/data/points2d.hpp"
#include "kinelab/data/points3d.hpp"
#include "kinelab/data/series.hpp"
#include "kinelab/sdk_export.hpp"

namespace kinelab {

/// The kinds of data a port carries. Zero is "invalid" so a forgotten field is caught.
/// Enumerator k (k >= 1) is alternative k - 1 of Data. Append only (see above).
enum class DataKind { invalid = 0, points2d, points3d, camera_set, series, events, image_sequence, analog };

/// One value flowing between stages.
using Data = std::variant<std::shared_ptr<const Points2D>, std::shared_ptr<const Points3D>,
                          std::shared_ptr<const CameraSet>, std::shared_ptr<const SeriesSet>,
                          std::shared_ptr<const EventList>, std::shared_ptr<const ImageSequence>,
                          std::shared_ptr<const AnalogSet>>;

/// The kind held by `d`.
KINELAB_SDK_EXPORT DataKind kind_of(const Data& d);
/// Type name as users see it: "Points2D", "Points3D", "CameraSet", "Series", "Events",
/// "ImageSequence", "Analog".
KINELAB_SDK_EXPORT std::string_view to_string(DataKind kind);

/// Compile-time kind of a payload type.
template <class T> constexpr DataKind data_kind_v = DataKind::invalid;
template <> inline constexpr DataKind data_kind_v<Points2D> = DataKind::points2d;
template <> inline constexpr DataKind data_kind_v<Points3D> = DataKind::points3d;
template <> inline constexpr DataKind data_kind_v<CameraSet> = DataKind::camera_set;
template <> inline constexpr DataKind data_kind_v<SeriesSet> = DataKind::series;
template <> inline constexpr DataKind data_kind_v<EventList> = DataKind::events;
template <> inline constexpr DataKind data_kind_v<ImageSequence> = DataKind::image_sequence;
template <> inline constexpr DataKind data_kind_v<AnalogSet> = DataKind::analog;

}  // namespace kinelab
