#pragma once
/// \file
/// The exceptions a plugin throws. They are defined (key functions and type_info) in the
/// SDK library, which host and plugins share, so a host can catch them by type.
/// The host catches everything at the plugin boundary and converts it to a message that
/// names the stage id and the plugin while the plugin's library is still loaded.

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>

#include "kinelab/sdk_export.hpp"

namespace kinelab {

/// Base of every kinelab error.
class KINELAB_SDK_EXPORT Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message);
  ~Error() override;
};

/// A parameter value a plugin refuses (beyond the declared type and range checks the host
/// already made). The host reports it at the parameter's line in the config, exit status 2;
/// for a map parameter (e.g. camera -> frame) with a `key`, at that key's line and column.
class KINELAB_SDK_EXPORT ParamError : public Error {
 public:
  /// `param` is the parameter name as declared, `message` says what is wrong and what to do.
  ParamError(std::string param, const std::string& message);
  /// Same, about entry `key` of map parameter `param` (e.g. camera 'lfet' of `sync_frames`).
  ParamError(std::string param, std::string key, const std::string& message);
  ~ParamError() override;
  /// The declared parameter name the error is about.
  const std::string& param() const noexcept;
  /// The map key the error is about; empty when it is about the whole parameter.
  const std::string& key() const noexcept;

 private:
  struct Impl;                        // the parameter name and map key
  std::shared_ptr<const Impl> impl_;  // pimpl, shared: copying an exception must not throw
};

/// Thrown from Stage::describe(): camera `name` of value `index` on input port `port` does
/// not fit this stage's other inputs (a calibration naming camera 'lfet' for 2D points of
/// 'left'). When the producing stage took the name from a parameter (see
/// DataDescription::cameras_param) the host reports the mistake at that parameter's key;
/// otherwise at this stage.
class KINELAB_SDK_EXPORT InputNameError : public Error {
 public:
  InputNameError(std::string port, std::size_t index, std::string name, const std::string& message);
  ~InputNameError() override;
  const std::string& port() const noexcept;
  std::size_t index() const noexcept;
  const std::string& name() const noexcept;

 private:
  struct Impl;                        // port, index and name
  std::shared_ptr<const Impl> impl_;  // pimpl, shared: copying an exception must not throw
};

/// A plugin read a parameter as another type than it declared (e.g. Params::number on a
/// declared string): a bug in the plugin, not in the user's config. Thrown by the Params
/// accessors; the host names the plugin and its library and asks to report it.
class KINELAB_SDK_EXPORT ParamTypeError : public Error {
 public:
  /// `declared` as in the docs ("string", "map<number>"), `requested` e.g. "a number".
  ParamTypeError(std::string param, std::string declared, std::string requested);
  ~ParamTypeError() override;
  const std::string& param() const noexcept;
  const std::string& declared() const noexcept;
  const std::string& requested() const noexcept;

 private:
  struct Impl;                        // param, declared and requested
  std::shared_ptr<const Impl> impl_;  // pimpl, shared: copying an exception must not throw
};

/// Bad input data: a malformed file, a missing column, too few points to calibrate...
/// Messages name the file and line where there is one ("left.csv:17: ...").
class KINELAB_SDK_EXPORT DataError : public Error {
 public:
  explicit DataError(const std::string& message);
  ~DataError() override;
};

}  // namespace kinelab
