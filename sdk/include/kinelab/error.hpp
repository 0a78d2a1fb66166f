#pragma once
/// \file
/// The exceptions a plugin throws. They are defined (key functions and type_info) in the
/// SDK library, which host and plugins share, so a host can catch them by type.
/// The host catches everything at the plugin boundary and converts it to a message that
/// names the stage id and the plugin while the plugin's library is still loaded.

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
/// already made). The host reports it at the parameter's line in the config, exit status 2.
class KINELAB_SDK_EXPORT ParamError : public Error {
 public:
  /// `param` is the parameter name as declared, `message` says what is wrong and what to do.
  ParamError(std::string param, const std::string& message);
  ~ParamError() override;
  /// The declared parameter name the error is about.
  const std::string& param() const noexcept;

 private:
  struct Impl;                        // the parameter name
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
