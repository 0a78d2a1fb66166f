#include "kinelab/error.hpp"

#include <memory>
#include <string>
#include <utility>

namespace kinelab {

Error::Error(const std::string& message) : std::runtime_error(message) {}
Error::~Error() = default;

struct ParamError::Impl {
  std::string param;
};

ParamError::ParamError(std::string param, const std::string& message)
    : Error(message), impl_(std::make_shared<const Impl>(Impl{std::move(param)})) {}
const std::string& ParamError::param() const noexcept { return impl_->param; }
ParamError::~ParamError() = default;

DataError::DataError(const std::string& message) : Error(message) {}
DataError::~DataError() = default;

}  // namespace kinelab
