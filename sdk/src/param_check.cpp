// Checking parameter values against their declarations and filling defaults: the one
// implementation the host's validator and the testing kit (kinelab/testing.hpp) share.
#include <algorithm>
#include <cmath>
#include <functional>

#include "kinelab/params.hpp"

namespace kinelab {
namespace {

std::optional<std::string> check_number(const ParamSpec& spec, const Value& v, bool integer_only) {
  if (integer_only ? !v.is_integer() : !v.is_number())
    return std::string("expected ") + (integer_only ? "an integer" : "a number") + ", got " +
           Value::type_name(v.type()) + " " + v.to_text();
  const double x = v.as_number();
  if (std::isnan(x)) return std::string("expected a number, got NaN");
  if (x < spec.min_ || x > spec.max_)
    return "value " + v.to_text() + " is out of range " + spec.range_text() + (spec.unit_.empty() ? "" : " " + spec.unit_);
  return std::nullopt;
}

std::optional<std::string> check_map(const Value& v, const std::function<std::optional<std::string>(const Value&)>& each) {
  if (!v.is_map()) return std::string("expected a map (name: value), got ") + Value::type_name(v.type()) + " " + v.to_text();
  for (const auto& [k, e] : v.as_map())
    if (auto why = each(e)) return "entry '" + k + "': " + *why;
  return std::nullopt;
}

std::optional<std::string> check_list(const Value& v, const std::function<std::optional<std::string>(const Value&)>& each) {
  if (!v.is_list()) return std::string("expected a list, got ") + Value::type_name(v.type()) + " " + v.to_text();
  std::size_t i = 0;
  for (const auto& e : v.as_list()) {
    if (auto why = each(e)) return "item " + std::to_string(i) + ": " + *why;
    ++i;
  }
  return std::nullopt;
}

std::optional<std::string> check_string(const Value& v) {
  if (!v.is_string()) return std::string("expected a string, got ") + Value::type_name(v.type()) + " " + v.to_text();
  return std::nullopt;
}

std::optional<std::string> check_path(const Value& v) {
  if (auto why = check_string(v)) return why;
  if (v.as_string().empty()) return std::string("expected a file path, got an empty string");
  return std::nullopt;
}

}  // namespace

std::optional<std::string> check_param_value(const ParamSpec& spec, const Value& v) {
  switch (spec.type) {
    case ParamType::invalid: return std::string("parameter has no type");
    case ParamType::boolean:
      if (!v.is_bool()) return std::string("expected true or false, got ") + v.to_text();
      return std::nullopt;
    case ParamType::integer: return check_number(spec, v, true);
    case ParamType::number: return check_number(spec, v, false);
    case ParamType::string: return check_string(v);
    case ParamType::choice: {
      if (auto why = check_string(v)) return why;
      for (const auto& c : spec.choices_)
        if (c == v.as_string()) return std::nullopt;
      std::string all;
      for (const auto& c : spec.choices_) all += (all.empty() ? "" : ", ") + c;
      return "'" + v.as_string() + "' is not one of: " + all;
    }
    case ParamType::path: return check_path(v);
    case ParamType::number_list: return check_list(v, [&](const Value& e) { return check_number(spec, e, false); });
    case ParamType::string_list: return check_list(v, check_string);
    case ParamType::number_map: return check_map(v, [&](const Value& e) { return check_number(spec, e, false); });
    case ParamType::string_map: return check_map(v, check_string);
    case ParamType::path_map: return check_map(v, check_path);
    case ParamType::any: return std::nullopt;
  }
  return std::string("unknown parameter type");
}

Value resolve_param_paths(const ParamSpec& spec, const Value& v, const std::filesystem::path& base_dir) {
  auto resolve = [&](const Value& s) {
    Value out(std::filesystem::weakly_canonical(base_dir / s.as_string()).string());
    out.line = s.line;
    out.column = s.column;
    out.key_line = s.key_line;
    out.key_column = s.key_column;
    return out;
  };
  if (spec.type == ParamType::path) return resolve(v);
  if (spec.type == ParamType::path_map) {
    Value::Map m;
    for (const auto& [k, e] : v.as_map()) m.emplace_back(k, resolve(e));
    Value out(std::move(m));
    out.line = v.line;
    out.column = v.column;
    out.key_line = v.key_line;
    out.key_column = v.key_column;
    return out;
  }
  return v;
}

std::string describe_param(const ParamSpec& spec) {
  std::string s = to_string(spec.type);
  if (!spec.unit_.empty()) s += ", " + spec.unit_;
  if (const auto r = spec.range_text(); !r.empty()) s += ", in " + r;
  if (spec.type == ParamType::choice) {
    std::string all;
    for (const auto& c : spec.choices_) all += (all.empty() ? "" : " | ") + c;
    s += ": " + all;
  }
  if (spec.required_) s += ", required";
  else if (spec.default_) s += ", default " + spec.default_->to_text();
  else s += ", optional";
  return s;
}

CheckedParams check_params(const std::string& plugin_name, const std::string& stage_id,
                           const std::vector<ParamSpec>& specs, const Value& with,
                           const std::filesystem::path& base_dir, const SuggestFunction& suggest) {
  CheckedParams out;
  std::vector<std::string> declared;
  for (const auto& p : specs) declared.push_back(p.name);
  auto fill = [&](const std::string& name, Value v) {
    out.values[name] = std::move(v);
    out.order.push_back(name);
  };
  if (with.is_map()) {
    for (const auto& entry : with.as_map()) {
      // Named references, not a structured binding: clang 14 cannot capture a binding in a lambda.
      const auto& name = entry.first;
      const auto& v = entry.second;
      auto spec = std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& p) { return p.name == name; });
      if (spec == specs.end()) {
        std::string known;
        for (const auto& d : declared) known += (known.empty() ? "" : ", ") + d;
        out.problems.push_back({ParamProblem::Kind::unknown, name,
                                "unknown parameter '" + name + "' for plugin " + plugin_name +
                                    (suggest ? suggest(name, declared) : std::string()) +
                                    (known.empty() ? "; it takes no parameters" : "; it takes: " + known)});
        continue;
      }
      if (v.is_null() && !spec->required_) continue;  // "param:" with no value = use the default (below)
      if (auto why = check_param_value(*spec, v)) {
        out.problems.push_back({ParamProblem::Kind::bad_value, name, "parameter '" + name + "' of " + plugin_name + ": " + *why});
        continue;
      }
      fill(name, resolve_param_paths(*spec, v, base_dir));
    }
  }
  for (const auto& spec : specs) {
    if (out.values.count(spec.name)) continue;
    const Value* given = with.is_map() ? with.find(spec.name) : nullptr;
    if (given && !given->is_null()) continue;  // already reported
    if (spec.default_) {
      fill(spec.name, resolve_param_paths(spec, *spec.default_, base_dir));
    } else if (spec.required_) {
      out.problems.push_back({ParamProblem::Kind::missing_required, spec.name,
                              "stage '" + stage_id + "' (" + plugin_name + ") is missing required parameter '" +
                                  spec.name + "' (" + describe_param(spec) + "): " + spec.doc});
    }
  }
  return out;
}

}  // namespace kinelab
