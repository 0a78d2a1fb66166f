#include "manifest_json.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include <kinelab/json.hpp>

namespace kinelab::tools {
namespace {

// Shortest text that reads back as the same double, always with a '.' or an exponent so
// the host reads it back as a number and not as an integer.
std::string number_text(double d) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, d);
  std::string s(buf, end);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

const char* count_text(Multiplicity m) {
  switch (m) {
    case Multiplicity::one: return "one";
    case Multiplicity::optional: return "optional";
    case Multiplicity::many: return "many";
    case Multiplicity::invalid: return "invalid";
  }
  return "invalid";
}

bool finite_everywhere(const Value& v) {
  if (v.type() == Value::Type::number) return std::isfinite(v.as_number());
  if (v.is_list())
    for (const auto& e : v.as_list())
      if (!finite_everywhere(e)) return false;
  if (v.is_map())
    for (const auto& [k, e] : v.as_map())
      if (!finite_everywhere(e)) return false;
  return true;
}

void write_value(std::ostream& s, const Value& v) {
  switch (v.type()) {
    case Value::Type::null: s << "null"; break;
    case Value::Type::boolean: s << (v.as_bool() ? "true" : "false"); break;
    case Value::Type::integer: s << v.as_integer(); break;
    case Value::Type::number: s << number_text(v.as_number()); break;
    case Value::Type::string: s << kinelab::json_quote(v.as_string()); break;
    case Value::Type::list: {
      s << "[";
      bool first = true;
      for (const auto& e : v.as_list()) {
        s << (first ? "" : ", ");
        write_value(s, e);
        first = false;
      }
      s << "]";
      break;
    }
    case Value::Type::map: {
      s << "{";
      bool first = true;
      for (const auto& [k, e] : v.as_map()) {
        s << (first ? "" : ", ") << kinelab::json_quote(k) << ": ";
        write_value(s, e);
        first = false;
      }
      s << "}";
      break;
    }
  }
}

void write_bound(std::ostream& s, double d) {
  if (std::isinf(d)) s << "null";  // unbounded
  else s << number_text(d);
}

void write_ports(std::ostream& s, const std::vector<PortSpec>& ports) {
  s << "[";
  for (std::size_t i = 0; i < ports.size(); ++i) {
    const auto& p = ports[i];
    s << (i ? ",\n      " : "\n      ") << "{\"name\": " << kinelab::json_quote(p.name) << ", \"kind\": " << kinelab::json_quote(to_string(p.kind))
      << ", \"count\": " << kinelab::json_quote(count_text(p.count)) << ", \"doc\": " << kinelab::json_quote(p.doc) << "}";
  }
  s << (ports.empty() ? "]" : "\n    ]");
}

void write_declaration(std::ostream& s, const PluginInfo& info) {
  s << "{\n    \"struct_size\": " << info.struct_size << ",\n    \"name\": " << kinelab::json_quote(info.name) << ",\n    \"kind\": " << kinelab::json_quote(to_string(info.kind))
    << ",\n    \"version\": " << kinelab::json_quote(info.version) << ",\n    \"summary\": " << kinelab::json_quote(info.summary)
    << ",\n    \"doc\": " << kinelab::json_quote(info.doc) << ",\n    \"needs_model\": " << (info.needs_model ? "true" : "false")
    << ",\n    \"needs_display\": " << (info.needs_display ? "true" : "false") << ",\n    \"inputs\": ";
  write_ports(s, info.inputs);
  s << ",\n    \"outputs\": ";
  write_ports(s, info.outputs);
  s << ",\n    \"params\": [";
  for (std::size_t i = 0; i < info.params.size(); ++i) {
    const auto& p = info.params[i];
    s << (i ? ",\n      " : "\n      ") << "{\"name\": " << kinelab::json_quote(p.name) << ", \"type\": " << kinelab::json_quote(to_string(p.type))
      << ", \"unit\": " << kinelab::json_quote(p.unit_) << ", \"required\": " << (p.required_ ? "true" : "false")
      << ", \"has_default\": " << (p.default_ ? "true" : "false") << ", \"default\": ";
    if (p.default_) write_value(s, *p.default_);
    else s << "null";
    s << ", \"min\": ";
    write_bound(s, p.min_);
    s << ", \"max\": ";
    write_bound(s, p.max_);
    s << ", \"choices\": [";
    for (std::size_t c = 0; c < p.choices_.size(); ++c) s << (c ? ", " : "") << kinelab::json_quote(p.choices_[c]);
    s << "], \"doc\": " << kinelab::json_quote(p.doc) << "}";
  }
  s << (info.params.empty() ? "]" : "\n    ]") << "\n  }";
}

void write_abi(std::ostream& s, const AbiRecord& r) {
  // compiler_id is a fixed array: write it up to its first NUL.
  std::string compiler(r.compiler_id, strnlen(r.compiler_id, sizeof r.compiler_id));
  s << "{\"magic\": " << r.magic << ", \"record_size\": " << r.record_size << ", \"record_version\": " << r.record_version
    << ", \"sdk_major\": " << r.sdk_major << ", \"sdk_minor\": " << r.sdk_minor << ", \"sdk_patch\": " << r.sdk_patch
    << ",\n          \"compiler_id\": " << kinelab::json_quote(compiler) << ", \"compiler_major\": " << r.compiler_major
    << ", \"cxx_abi\": " << r.cxx_abi << ", \"glibcxx_cxx11_abi\": " << r.glibcxx_cxx11_abi
    << ",\n          \"eigen_version\": " << r.eigen_version << ", \"eigen_max_align_bytes\": " << r.eigen_max_align_bytes
    << ", \"pointer_bits\": " << r.pointer_bits << "}";
}

}  // namespace

std::optional<std::string> unwritable(const PluginInfo& info) {
  for (const auto& p : info.params)
    if (p.default_ && !finite_everywhere(*p.default_))
      return "the default of parameter '" + p.name + "' is not a finite number";
  return std::nullopt;
}

std::string manifest_json(const ManifestContents& m) {
  std::ostringstream s;
  s << "{\n  \"kinelab_manifest\": " << kManifestFormat << ",\n  \"library\": {\"file\": " << kinelab::json_quote(m.file)
    << ", \"size\": " << m.size << ", \"sha256\": " << kinelab::json_quote(m.sha256) << "},\n  \"abi\": ";
  if (m.abi) write_abi(s, *m.abi);
  else s << "null";
  s << ",\n  \"declaration\": ";
  if (m.declaration) write_declaration(s, *m.declaration);
  else s << "null";
  s << ",\n  \"problem\": " << kinelab::json_quote(m.problem) << "\n}\n";
  return s.str();
}

}  // namespace kinelab::tools
