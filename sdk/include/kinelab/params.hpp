#pragma once
/// \file
/// Parameter declarations (one per parameter: type, unit, range, default, doc) and the
/// validated values a plugin receives. The declaration drives validation, `kinelab
/// describe` and the generated plugin reference, so it is written once.

#include <cstdint>
#include <filesystem>
#include <functional>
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
  /// Used by the host: also the declared type of every parameter, so that an accessor of
  /// another type (Params::number on a declared string) throws ParamTypeError, the plugin's
  /// bug, rather than a ParamError about the user's value.
  Params(std::map<std::string, Value> values, std::map<std::string, ParamType> declared);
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
  template <class F>
  auto checked(const std::string& name, const char* requested, F&& f) const -> decltype(f());

  struct Impl;                  // the values and declared types by name
  std::unique_ptr<Impl> impl_;  // pimpl; null when there are no parameters
};

/// Why `value` does not fit `spec` (type, range, choices), or nothing when it does, e.g.
/// "value -3 is out of range [0.01, inf) Hz". The host and kinelab/testing.hpp share it.
KINELAB_SDK_EXPORT std::optional<std::string> check_param_value(const ParamSpec& spec, const Value& value);

/// `value` with its path strings (type path / path_map) made absolute against `base_dir`;
/// other types unchanged. Source positions are kept.
KINELAB_SDK_EXPORT Value resolve_param_paths(const ParamSpec& spec, const Value& value,
                                             const std::filesystem::path& base_dir);

/// One-line description of a declaration for messages and `describe`:
/// "number, Hz, in [0.01, inf), default 6".
KINELAB_SDK_EXPORT std::string describe_param(const ParamSpec& spec);

/// One problem check_params found.
struct ParamProblem {
  /// What is wrong. Zero is "invalid".
  enum class Kind { invalid = 0, unknown, bad_value, missing_required };
  Kind kind = Kind::invalid;
  std::string param;    ///< the parameter's name as given (unknown) or declared
  std::string message;  ///< one line, exactly as the host prints it after FILE:LINE:COL
};

/// What check_params gives.
struct CheckedParams {
  /// The values Plugin::create receives: given ones checked, paths absolute, defaults filled.
  std::map<std::string, Value> values;
  /// Names of `values` in the order they were filled: given ones in the config's order,
  /// then defaulted ones in declaration order.
  std::vector<std::string> order;
  /// Everything wrong, in the order found (given ones first, then missing required ones).
  std::vector<ParamProblem> problems;
};

/// Turns `suggest(word, known)` into a did-you-mean suffix ("; did you mean 'x'?") or "".
using SuggestFunction = std::function<std::string(const std::string& word, const std::vector<std::string>& known)>;

/// Checks a stage's `with:` map (`with` is a map or null) against the declarations `specs` of
/// plugin `plugin_name`, exactly as the host does at validation: unknown names are refused
/// (with `suggest`'s did-you-mean when given), values checked with check_param_value, a null
/// value of an optional parameter means "use the default", path values are resolved against
/// `base_dir`, defaults are filled in and missing required parameters are reported.
KINELAB_SDK_EXPORT CheckedParams check_params(const std::string& plugin_name, const std::string& stage_id,
                                              const std::vector<ParamSpec>& specs, const Value& with,
                                              const std::filesystem::path& base_dir,
                                              const SuggestFunction& suggest = {});

}  // namespace kinelab
