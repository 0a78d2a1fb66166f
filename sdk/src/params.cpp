#include "kinelab/params.hpp"

#include <cmath>
#include <memory>
#include <utility>
#include <sstream>

#include "kinelab/error.hpp"

namespace kinelab {
namespace {

ParamSpec make(std::string name, ParamType type, std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = type;
  s.doc = std::move(doc);
  return s;
}

std::string bound_text(double v) {
  if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

const char* to_string(ParamType type) {
  switch (type) {
    case ParamType::invalid: return "invalid";
    case ParamType::boolean: return "boolean";
    case ParamType::integer: return "integer";
    case ParamType::number: return "number";
    case ParamType::string: return "string";
    case ParamType::choice: return "choice";
    case ParamType::path: return "path";
    case ParamType::number_list: return "list<number>";
    case ParamType::string_list: return "list<string>";
    case ParamType::number_map: return "map<number>";
    case ParamType::string_map: return "map<string>";
    case ParamType::path_map: return "map<path>";
    case ParamType::any: return "any";
  }
  return "invalid";
}

ParamSpec ParamSpec::boolean(std::string n, std::string d) { return make(std::move(n), ParamType::boolean, std::move(d)); }
ParamSpec ParamSpec::integer(std::string n, std::string d) { return make(std::move(n), ParamType::integer, std::move(d)); }
ParamSpec ParamSpec::number(std::string n, std::string d) { return make(std::move(n), ParamType::number, std::move(d)); }
ParamSpec ParamSpec::string(std::string n, std::string d) { return make(std::move(n), ParamType::string, std::move(d)); }
ParamSpec ParamSpec::choice(std::string n, std::string d, std::vector<std::string> c) {
  auto s = make(std::move(n), ParamType::choice, std::move(d));
  s.choices_ = std::move(c);
  return s;
}
ParamSpec ParamSpec::path(std::string n, std::string d) { return make(std::move(n), ParamType::path, std::move(d)); }
ParamSpec ParamSpec::number_list(std::string n, std::string d) { return make(std::move(n), ParamType::number_list, std::move(d)); }
ParamSpec ParamSpec::string_list(std::string n, std::string d) { return make(std::move(n), ParamType::string_list, std::move(d)); }
ParamSpec ParamSpec::number_map(std::string n, std::string d) { return make(std::move(n), ParamType::number_map, std::move(d)); }
ParamSpec ParamSpec::string_map(std::string n, std::string d) { return make(std::move(n), ParamType::string_map, std::move(d)); }
ParamSpec ParamSpec::path_map(std::string n, std::string d) { return make(std::move(n), ParamType::path_map, std::move(d)); }
ParamSpec ParamSpec::any(std::string n, std::string d) { return make(std::move(n), ParamType::any, std::move(d)); }

std::string ParamSpec::range_text() const {
  if (std::isinf(min_) && std::isinf(max_)) return "";
  // Built with a stream: GCC 12 warns falsely (-Wrestrict) on a chain of string operator+.
  std::ostringstream s;
  s << (std::isinf(min_) ? "(" : "[") << bound_text(min_) << ", " << bound_text(max_)
    << (std::isinf(max_) ? ")" : "]");
  return s.str();
}

struct Params::Impl {
  std::map<std::string, Value> values;
  std::map<std::string, ParamType> declared;  // empty when built without declarations
};

Params::Params() = default;
Params::Params(std::map<std::string, Value> values) : impl_(std::make_unique<Impl>(Impl{std::move(values), {}})) {}
Params::Params(std::map<std::string, Value> values, std::map<std::string, ParamType> declared)
    : impl_(std::make_unique<Impl>(Impl{std::move(values), std::move(declared)})) {}
Params::Params(const Params& other) : impl_(other.impl_ ? std::make_unique<Impl>(*other.impl_) : nullptr) {}
Params::Params(Params&& other) noexcept = default;
Params& Params::operator=(const Params& other) {
  if (this != &other) *this = Params(other);
  return *this;
}
Params& Params::operator=(Params&& other) noexcept = default;
Params::~Params() = default;

const std::map<std::string, Value>& Params::all() const {
  static const std::map<std::string, Value> none;
  return impl_ ? impl_->values : none;
}
bool Params::has(const std::string& name) const { return all().count(name) != 0; }

const Value& Params::value(const std::string& name) const {
  const auto& values = all();
  auto it = values.find(name);
  if (it == values.end()) throw ParamError(name, "parameter '" + name + "' is not set and has no default");
  return it->second;
}

// A value of another type than the accessor's: the plugin's bug when the declaration says
// so (the host checked the value against it), else a ParamError about the value.
template <class F>
auto Params::checked(const std::string& name, const char* requested, F&& f) const -> decltype(f()) {
  try {
    return f();
  } catch (const ParamError&) {
    throw;
  } catch (const Error& e) {
    if (impl_) {
      auto it = impl_->declared.find(name);
      if (it != impl_->declared.end() && it->second != ParamType::any)
        throw ParamTypeError(name, to_string(it->second), requested);
    }
    throw ParamError(name, "parameter '" + name + "': " + e.what());
  }
}

bool Params::boolean(const std::string& n) const { return checked(n, "a boolean", [&] { return value(n).as_bool(); }); }
std::int64_t Params::integer(const std::string& n) const { return checked(n, "an integer", [&] { return value(n).as_integer(); }); }
double Params::number(const std::string& n) const { return checked(n, "a number", [&] { return value(n).as_number(); }); }
const std::string& Params::string(const std::string& n) const {
  return checked(n, "a string", [&]() -> const std::string& { return value(n).as_string(); });
}
std::filesystem::path Params::path(const std::string& n) const {
  return checked(n, "a path", [&] { return std::filesystem::path(value(n).as_string()); });
}
std::vector<double> Params::number_list(const std::string& n) const {
  return checked(n, "a list of numbers", [&] {
    std::vector<double> out;
    for (const auto& v : value(n).as_list()) out.push_back(v.as_number());
    return out;
  });
}
std::vector<std::string> Params::string_list(const std::string& n) const {
  return checked(n, "a list of strings", [&] {
    std::vector<std::string> out;
    for (const auto& v : value(n).as_list()) out.push_back(v.as_string());
    return out;
  });
}
std::vector<std::pair<std::string, double>> Params::number_map(const std::string& n) const {
  return checked(n, "a map of numbers", [&] {
    std::vector<std::pair<std::string, double>> out;
    for (const auto& [k, v] : value(n).as_map()) out.emplace_back(k, v.as_number());
    return out;
  });
}
std::vector<std::pair<std::string, std::string>> Params::string_map(const std::string& n) const {
  return checked(n, "a map of strings", [&] {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& [k, v] : value(n).as_map()) out.emplace_back(k, v.as_string());
    return out;
  });
}
std::vector<std::pair<std::string, std::filesystem::path>> Params::path_map(const std::string& n) const {
  return checked(n, "a map of paths", [&] {
    std::vector<std::pair<std::string, std::filesystem::path>> out;
    for (const auto& [k, v] : value(n).as_map()) out.emplace_back(k, std::filesystem::path(v.as_string()));
    return out;
  });
}

}  // namespace kinelab
