#pragma once
/// \file
/// Parameter declarations (one per parameter: type, unit, range, default, doc) and the
/// validated values a plugin receives. The declaration drives validation, `kinelab
/// describe` and the generated plugin reference, so it is written once.

#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "kinelab/sdk_export.hpp"
#include "kinelab/value.hpp"

namespace kinelab {

/// Parameter types. Zero is "invalid".
enum class ParamType {
  invalid = 0,
  boolean,      ///< true / false
  integer,      ///< whole number, range-checked
  number,       ///< real number, range-checked
  string,       ///< any text
  choice,       ///< one of `choices`
  path,         ///< file path, relative to the config file; an input file the run never overwrites
  number_list,  ///< list of numbers, each range-checked
  string_list,  ///< list of strings
  number_map,   ///< map name -> number, each range-checked (e.g. camera -> sync frame)
  string_map,   ///< map name -> string
  path_map,     ///< map name -> path (e.g. camera -> image points CSV)
  any,          ///< any YAML value; the plugin checks it in Plugin::create
};

/// Type name as shown in docs: "boolean", "integer", "number", "string", "choice", "path",
/// "list<number>", "list<string>", "map<number>", "map<string>", "map<path>", "any".
KINELAB_SDK_EXPORT const char* to_string(ParamType type);

/// Declaration of one parameter. Build it with the named constructors and chain setters:
/// `ParamSpec::number("cutoff_hz", "Low-pass cutoff frequency").unit("Hz").min(0.01).def(6.0)`.
struct KINELAB_SDK_EXPORT ParamSpec {
  std::string name;                 ///< as written under `with:`
  ParamType type = ParamType::invalid;
  std::string doc;                  ///< one or two sentences
  std::string unit_;                ///< e.g. "Hz", "frames", "px"; empty when dimensionless
  std::optional<Value> default_;    ///< used when the config omits the parameter
  bool required_ = false;           ///< the config must set it
  double min_ = -std::numeric_limits<double>::infinity();  ///< inclusive lower bound
  double max_ = std::numeric_limits<double>::infinity();   ///< inclusive upper bound
  std::vector<std::string> choices_;  ///< allowed values of a choice

  static ParamSpec boolean(std::string name, std::string doc);
  static ParamSpec integer(std::string name, std::string doc);
  static ParamSpec number(std::string name, std::string doc);
  static ParamSpec string(std::string name, std::string doc);
  static ParamSpec choice(std::string name, std::string doc, std::vector<std::string> choices);
  static ParamSpec path(std::string name, std::string doc);
  static ParamSpec number_list(std::string name, std::string doc);
  static ParamSpec string_list(std::string name, std::string doc);
  static ParamSpec number_map(std::string name, std::string doc);
  static ParamSpec string_map(std::string name, std::string doc);
  static ParamSpec path_map(std::string name, std::string doc);
  static ParamSpec any(std::string name, std::string doc);

  ParamSpec& unit(std::string u) { unit_ = std::move(u); return *this; }
  ParamSpec& def(Value v) { default_ = std::move(v); return *this; }
  ParamSpec& required() { required_ = true; return *this; }
  ParamSpec& min(double m) { min_ = m; return *this; }
  ParamSpec& max(double m) { max_ = m; return *this; }
  ParamSpec& range(double lo, double hi) { min_ = lo; max_ = hi; return *this; }

  /// Range as text, e.g. "[0.01, inf)", empty when unbounded.
  std::string range_text() const;
};

/// The validated parameters of one stage: every declared parameter that the config set or
/// that has a default. Paths are absolute (resolved against the config file's folder).
class KINELAB_SDK_EXPORT Params {
 public:
  /// No parameters.
  Params();
  /// Used by the host: `values` already checked against the declarations.
  explicit Params(std::map<std::string, Value> values);
  Params(const Params& other);
  /// Takes over `other`'s values; `other` is left with none.
  Params(Params&& other) noexcept;
  Params& operator=(const Params& other);
  Params& operator=(Params&& other) noexcept;
  ~Params();

  /// True when the parameter has a value (set or defaulted).
  bool has(const std::string& name) const;
  /// The raw value; throws ParamError when absent.
  const Value& value(const std::string& name) const;
  bool boolean(const std::string& name) const;
  std::int64_t integer(const std::string& name) const;
  double number(const std::string& name) const;
  const std::string& string(const std::string& name) const;
  std::filesystem::path path(const std::string& name) const;
  std::vector<double> number_list(const std::string& name) const;
  std::vector<std::string> string_list(const std::string& name) const;
  std::vector<std::pair<std::string, double>> number_map(const std::string& name) const;
  std::vector<std::pair<std::string, std::string>> string_map(const std::string& name) const;
  std::vector<std::pair<std::string, std::filesystem::path>> path_map(const std::string& name) const;
  /// All values, by name.
  const std::map<std::string, Value>& all() const;

 private:
  struct Impl;                  // the values by name
  std::unique_ptr<Impl> impl_;  // pimpl; null when there are no parameters
};

}  // namespace kinelab
