#include "kinelab/error.hpp"

namespace kinelab {

Error::Error(const std::string& message) : std::runtime_error(message) {}
Error::~Error() = default;

ParamError::ParamError(std::string param, const std::string& message)
    : Error(message), param_(std::move(param)) {}
ParamError::ParamError(std::string param, std::string key, const std::string& message)
    : Error(message), param_(std::move(param)), key_(std::move(key)) {}
ParamError::~ParamError() = default;

InputNameError::InputNameError(std::string port, std::size_t index, std::string name, const std::string& message)
    : Error(message), port_(std::move(port)), index_(index), name_(std::move(name)) {}
InputNameError::~InputNameError() = default;

ParamTypeError::ParamTypeError(std::string param, std::string declared, std::string requested)
    : Error("read parameter '" + param + "' (declared " + declared + ") as " + requested +
            ": a bug in the plugin, report it to its author"),
      param_(std::move(param)), declared_(std::move(declared)), requested_(std::move(requested)) {}
ParamTypeError::~ParamTypeError() = default;

DataError::DataError(const std::string& message) : Error(message) {}
DataError::~DataError() = default;

}  // namespace kinelab
