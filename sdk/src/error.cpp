#include "kinelab/error.hpp"

#include <memory>
#include <string>
#include <utility>

namespace kinelab {

Error::Error(const std::string& message) : std::runtime_error(message) {}
Error::~Error() = default;

struct ParamError::Impl {
  std::string param;
  std::string key;
};

ParamError::ParamError(std::string param, const std::string& message)
    : Error(message), impl_(std::make_shared<const Impl>(Impl{std::move(param), {}})) {}
ParamError::ParamError(std::string param, std::string key, const std::string& message)
    : Error(message), impl_(std::make_shared<const Impl>(Impl{std::move(param), std::move(key)})) {}
const std::string& ParamError::param() const noexcept { return impl_->param; }
const std::string& ParamError::key() const noexcept { return impl_->key; }
ParamError::~ParamError() = default;

struct InputNameError::Impl {
  std::string port;
  std::size_t index;
  std::string name;
};

InputNameError::InputNameError(std::string port, std::size_t index, std::string name, const std::string& message)
    : Error(message), impl_(std::make_shared<const Impl>(Impl{std::move(port), index, std::move(name)})) {}
const std::string& InputNameError::port() const noexcept { return impl_->port; }
std::size_t InputNameError::index() const noexcept { return impl_->index; }
const std::string& InputNameError::name() const noexcept { return impl_->name; }
InputNameError::~InputNameError() = default;

struct ParamTypeError::Impl {
  std::string param, declared, requested;
};

ParamTypeError::ParamTypeError(std::string param, std::string declared, std::string requested)
    : Error("read parameter '" + param + "' (declared " + declared + ") as " + requested +
            ": a bug in the plugin, report it to its author"),
      impl_(std::make_shared<const Impl>(Impl{std::move(param), std::move(declared), std::move(requested)})) {}
const std::string& ParamTypeError::param() const noexcept { return impl_->param; }
const std::string& ParamTypeError::declared() const noexcept { return impl_->declared; }
const std::string& ParamTypeError::requested() const noexcept { return impl_->requested; }
ParamTypeError::~ParamTypeError() = default;

DataError::DataError(const std::string& message) : Error(message) {}
DataError::~DataError() = default;

}  // namespace kinelab
