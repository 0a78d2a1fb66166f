#pragma once
/// \file
/// What a port will carry, known before anything runs: the data kind, camera names,
/// landmark names, series names and units, the frame rate. At `validate` time the host
/// passes each stage (in run order) the descriptions of its inputs through
/// Stage::describe() and gets the descriptions of its outputs, so a stage can check its
/// parameters against its real inputs (a camera name under `sync_frames`, a landmark of a
/// metric) and fail at the parameter's line before the run. See docs/writing-a-plugin.md,
/// "Checking parameters against inputs".

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "kinelab/data.hpp"
#include "kinelab/sdk_export.hpp"

namespace kinelab {

/// A description of one value on a port. Each field is nullopt when the producing stage
/// cannot tell (a stage without describe(), a file whose header cannot be read): a consumer
/// checks only what is known, and never refuses a name it cannot check.
struct KINELAB_SDK_EXPORT DataDescription {
  using Names = std::vector<std::string>;
  DataKind kind = DataKind::invalid;
  std::optional<Names> cameras;    ///< Points2D: its camera (one name); CameraSet: the cameras
  std::optional<Names> landmarks;  ///< Points2D / Points3D: landmark names in column order
  std::optional<std::vector<SeriesInfo>> series;  ///< Series: names, units, meanings
  std::optional<double> fps;       ///< frame rate when known
  /// The producing stage's parameter that named `cameras` (calibrate.dlt: "image_points",
  /// one key per camera), or empty. A consumer that finds one of those names wrong throws
  /// InputNameError, and the host reports it at that key of the producing stage.
  std::string cameras_param;

  /// A description of `kind` with nothing known.
  static DataDescription unknown(DataKind kind);
  /// A Points2D of `camera` with `landmarks` (nullopt: unknown).
  static DataDescription points2d(std::string camera, std::optional<Names> landmarks);
  /// A Points3D with `landmarks` (nullopt: unknown).
  static DataDescription points3d(std::optional<Names> landmarks);
  /// A CameraSet of `cameras`.
  static DataDescription camera_set(Names cameras);
  /// A SeriesSet of `series`.
  static DataDescription series_set(std::vector<SeriesInfo> series);
};

/// The descriptions of a stage's inputs, by input port (several values on a `many` port).
class KINELAB_SDK_EXPORT InputDescriptions {
 public:
  InputDescriptions();
  InputDescriptions(const InputDescriptions& other);
  InputDescriptions(InputDescriptions&& other) noexcept;
  InputDescriptions& operator=(const InputDescriptions& other);
  InputDescriptions& operator=(InputDescriptions&& other) noexcept;
  ~InputDescriptions();
  /// Descriptions of the values that will arrive on `port` (empty when none).
  const std::vector<DataDescription>& port(std::string_view name) const;
  /// Camera names arriving on `port` (each Points2D's camera, each CameraSet's cameras), in
  /// order, without repeats; nullopt when a value there is unknown or nothing arrives.
  std::optional<std::vector<std::string>> cameras(std::string_view port) const;
  /// Landmark names arriving on `port` (of the first value; all values of a `many` port
  /// must have them all, so this is their intersection), nullopt when a value is unknown
  /// or nothing arrives.
  std::optional<std::vector<std::string>> landmarks(std::string_view port) const;
  /// Series names arriving on `port` (of every SeriesSet there, in order, without repeats),
  /// nullopt when a value there is unknown or nothing arrives.
  std::optional<std::vector<std::string>> series_names(std::string_view port) const;
  /// Used by the host.
  void add(const std::string& port, DataDescription description);

 private:
  struct Impl;                  // the descriptions by port
  std::unique_ptr<Impl> impl_;  // pimpl; null while empty
};

/// The descriptions of a stage's outputs, by output port. An output port the stage does
/// not describe is "unknown" to the stages downstream.
class KINELAB_SDK_EXPORT OutputDescriptions {
 public:
  OutputDescriptions();
  OutputDescriptions(const OutputDescriptions& other);
  OutputDescriptions(OutputDescriptions&& other) noexcept;
  OutputDescriptions& operator=(const OutputDescriptions& other);
  OutputDescriptions& operator=(OutputDescriptions&& other) noexcept;
  ~OutputDescriptions();
  /// Describes a value on output `port` (call several times for a `many` port).
  void add(const std::string& port, DataDescription description);
  /// Everything added, in order.
  const std::vector<std::pair<std::string, DataDescription>>& items() const;
  /// For a stage whose outputs keep its inputs' names (a filter): what arrives on each of
  /// `ports` leaves on the output port of the same name.
  static OutputDescriptions same_as(const InputDescriptions& inputs, const std::vector<std::string>& ports);

 private:
  struct Impl;                  // the descriptions in order
  std::unique_ptr<Impl> impl_;  // pimpl; null while empty
};

/// Throws ParamError(param, key, ...) when `name` is not one of `known`: "unknown <what>
/// 'lfet' (did you mean 'left'?); the inputs have <what>s: left, right". `key` is the map
/// key the name was written as (empty when `name` is a parameter's value). Does nothing
/// when `known` is nullopt (the inputs could not tell).
KINELAB_SDK_EXPORT void require_known_name(std::string_view what, const std::string& name,
                                           const std::optional<std::vector<std::string>>& known,
                                           const std::string& param, const std::string& key = {});

/// Checks the keys of map parameter `param` (e.g. the cameras of `sync_frames`) against
/// the `known` names: each key must be one (else ParamError at that key, with a
/// suggestion); with `every`, each known name must have a key (else ParamError at the
/// parameter, naming the first missing one). Does nothing when `known` is nullopt.
KINELAB_SDK_EXPORT void require_known_keys(std::string_view what, const std::vector<std::string>& keys,
                                           const std::optional<std::vector<std::string>>& known,
                                           const std::string& param, bool every);

}  // namespace kinelab
