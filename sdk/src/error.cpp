#include "kinelab/error.hpp"

namespace kinelab {

Error::Error(const std::string& message) : std::runtime_error(message) {}
Error::~Error() = default;

ParamError::ParamError(std::string param, const std::string& message)
    : Error(message), param_(std::move(param)) {}
ParamError::~ParamError() = default;

DataError::DataError(const std::string& message) : Error(message) {}
DataError::~DataError() = default;

}  // namespace kinelab
