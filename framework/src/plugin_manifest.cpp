#include "kinelab/host/plugin_manifest.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <kinelab/error.hpp>

#include <kinelab/json.hpp>
#include "kinelab/host/sha256.hpp"

namespace kinelab::host {
namespace {

// The format kinelab-manifest writes (sdk/tools/manifest/manifest_json.hpp).
constexpr std::int64_t kManifestFormat = 1;

[[noreturn]] void bad(const std::string& what) { throw std::runtime_error(what); }

const Value& field(const Value& obj, const std::string& key) {
  const Value* v = obj.find(key);
  if (!v) bad("no '" + key + "' field");
  return *v;
}

std::string text(const Value& obj, const std::string& key) {
  const Value& v = field(obj, key);
  if (!v.is_string()) bad("'" + key + "' is not a string");
  return v.as_string();
}

bool flag(const Value& obj, const std::string& key) {
  const Value& v = field(obj, key);
  if (!v.is_bool()) bad("'" + key + "' is not true or false");
  return v.as_bool();
}

std::int64_t integer(const Value& obj, const std::string& key) {
  const Value& v = field(obj, key);
  if (!v.is_integer()) bad("'" + key + "' is not an integer");
  return v.as_integer();
}

std::uint32_t u32(const Value& obj, const std::string& key) {
  const auto i = integer(obj, key);
  if (i < 0 || i > std::numeric_limits<std::uint32_t>::max()) bad("'" + key + "' is out of range");
  return static_cast<std::uint32_t>(i);
}

const Value::List& list(const Value& obj, const std::string& key) {
  const Value& v = field(obj, key);
  if (!v.is_list()) bad("'" + key + "' is not a list");
  return v.as_list();
}

// The enumerator whose to_string() is `name` (every to_string gives "invalid" beyond the
// last enumerator, so new enumerators need no change here).
template <class Enum>
Enum enum_named(const std::string& name, const char* what) {
  for (int k = 1; k < 256; ++k)
    if (std::string_view(to_string(static_cast<Enum>(k))) == name) return static_cast<Enum>(k);
  bad(std::string("unknown ") + what + " '" + name + "'");
}

Multiplicity multiplicity_named(const std::string& name) {
  if (name == "one") return Multiplicity::one;
  if (name == "optional") return Multiplicity::optional;
  if (name == "many") return Multiplicity::many;
  bad("unknown port count '" + name + "'");
}

double bound(const Value& obj, const std::string& key, double unbounded) {
  const Value& v = field(obj, key);
  if (v.is_null()) return unbounded;
  if (!v.is_number()) bad("'" + key + "' is not a number");
  return v.as_number();
}

std::vector<PortSpec> ports(const Value& decl, const std::string& key) {
  std::vector<PortSpec> out;
  for (const auto& p : list(decl, key))
    out.push_back({text(p, "name"), enum_named<DataKind>(text(p, "kind"), "data kind"), multiplicity_named(text(p, "count")),
                   text(p, "doc")});
  return out;
}

PluginInfo declaration_of(const Value& d) {
  PluginInfo info;
  // The layout size the plugin was compiled with: check_declaration refuses a stranger.
  const Value& size = field(d, "struct_size");
  if (!size.is_integer() || size.as_integer() < 0) bad("'struct_size' is not a non-negative integer");
  info.struct_size = static_cast<std::uint32_t>(size.as_integer());
  info.name = text(d, "name");
  info.kind = enum_named<PluginKind>(text(d, "kind"), "plugin kind");
  info.version = text(d, "version");
  info.summary = text(d, "summary");
  info.doc = text(d, "doc");
  info.needs_model = flag(d, "needs_model");
  info.needs_display = flag(d, "needs_display");
  info.inputs = ports(d, "inputs");
  info.outputs = ports(d, "outputs");
  for (const auto& p : list(d, "params")) {
    ParamSpec spec;
    spec.name = text(p, "name");
    spec.type = enum_named<ParamType>(text(p, "type"), "parameter type");
    spec.doc = text(p, "doc");
    spec.unit_ = text(p, "unit");
    spec.required_ = flag(p, "required");
    if (flag(p, "has_default")) spec.default_ = field(p, "default");  // JSON values carry no line or column
    spec.min_ = bound(p, "min", -std::numeric_limits<double>::infinity());
    spec.max_ = bound(p, "max", std::numeric_limits<double>::infinity());
    for (const auto& c : list(p, "choices")) {
      if (!c.is_string()) bad("a choice of '" + spec.name + "' is not a string");
      spec.choices_.push_back(c.as_string());
    }
    info.params.push_back(std::move(spec));
  }
  return info;
}

AbiRecord abi_of(const Value& a) {
  AbiRecord r{};
  r.magic = u32(a, "magic");
  r.record_size = u32(a, "record_size");
  r.record_version = u32(a, "record_version");
  r.sdk_major = u32(a, "sdk_major");
  r.sdk_minor = u32(a, "sdk_minor");
  r.sdk_patch = u32(a, "sdk_patch");
  const std::string compiler = text(a, "compiler_id");
  if (compiler.size() >= sizeof r.compiler_id) bad("'compiler_id' is too long");
  std::memcpy(r.compiler_id, compiler.c_str(), compiler.size() + 1);
  r.compiler_major = u32(a, "compiler_major");
  r.cxx_abi = u32(a, "cxx_abi");
  r.glibcxx_cxx11_abi = u32(a, "glibcxx_cxx11_abi");
  r.eigen_version = u32(a, "eigen_version");
  r.eigen_max_align_bytes = u32(a, "eigen_max_align_bytes");
  r.pointer_bits = u32(a, "pointer_bits");
  return r;
}

bool same_value(const Value& a, const Value& b) {
  if (a.type() != b.type()) return false;
  switch (a.type()) {
    case Value::Type::null: return true;
    case Value::Type::boolean: return a.as_bool() == b.as_bool();
    case Value::Type::integer: return a.as_integer() == b.as_integer();
    case Value::Type::number: {
      const double x = a.as_number(), y = b.as_number();
      return x == y || (std::isnan(x) && std::isnan(y));
    }
    case Value::Type::string: return a.as_string() == b.as_string();
    case Value::Type::list: {
      const auto &x = a.as_list(), &y = b.as_list();
      if (x.size() != y.size()) return false;
      for (std::size_t i = 0; i < x.size(); ++i)
        if (!same_value(x[i], y[i])) return false;
      return true;
    }
    case Value::Type::map: {
      const auto &x = a.as_map(), &y = b.as_map();
      if (x.size() != y.size()) return false;
      for (std::size_t i = 0; i < x.size(); ++i)
        if (x[i].first != y[i].first || !same_value(x[i].second, y[i].second)) return false;
      return true;
    }
  }
  return false;
}

std::optional<std::string> ports_difference(const std::vector<PortSpec>& a, const std::vector<PortSpec>& b,
                                            const char* what) {
  if (a.size() != b.size()) return std::string(what) + " ports";
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || a[i].kind != b[i].kind || a[i].count != b[i].count || a[i].doc != b[i].doc)
      return std::string(what) + " port '" + b[i].name + "'";
  return std::nullopt;
}

std::optional<std::string> param_difference(const ParamSpec& a, const ParamSpec& b) {
  const std::string p = "parameter '" + b.name + "' ";
  if (a.name != b.name) return "parameter names";
  if (a.type != b.type) return p + "type";
  if (a.doc != b.doc) return p + "doc";
  if (a.unit_ != b.unit_) return p + "unit";
  if (a.required_ != b.required_) return p + "required";
  if (a.default_.has_value() != b.default_.has_value() || (a.default_ && !same_value(*a.default_, *b.default_)))
    return p + "default";
  if (a.min_ != b.min_ || a.max_ != b.max_) return p + "range";
  if (a.choices_ != b.choices_) return p + "choices";
  return std::nullopt;
}

}  // namespace

std::filesystem::path manifest_path_for(const std::filesystem::path& library) {
  return library.parent_path() / (library.stem().string() + ".manifest.json");
}

PluginManifest read_manifest(const std::filesystem::path& manifest_file) {
  std::ifstream in(manifest_file, std::ios::binary);
  if (!in) bad("cannot read it");
  std::ostringstream buf;
  buf << in.rdbuf();
  Value root;
  // The strict JSON reader, not the YAML one: every scan reads every manifest, and YAML
  // parsing cost most of a short run's start-up (docs/benchmarks.md#fixed-cost).
  const std::string origin = manifest_file.filename().string();
  try {
    root = parse_json(buf.str(), origin);
  } catch (const Error& e) {
    std::string why = e.what();
    // "ORIGIN:LINE: not valid JSON at byte N: WHAT" (kinelab/json.hpp): keep "byte N: WHAT"
    if (const auto at = why.find("not valid JSON at "); at != std::string::npos) why.erase(0, at + 18);
    bad("not JSON: " + why);
  }
  if (!root.is_map()) bad("not a JSON object");
  if (integer(root, "kinelab_manifest") != kManifestFormat)
    bad("manifest format " + std::to_string(integer(root, "kinelab_manifest")) + ", this host reads format " +
        std::to_string(kManifestFormat));
  PluginManifest m;
  const Value& lib = field(root, "library");
  const auto size = integer(lib, "size");
  if (size < 0) bad("'size' is negative");
  m.size = static_cast<std::uintmax_t>(size);
  m.sha256 = text(lib, "sha256");
  if (const Value& a = field(root, "abi"); !a.is_null()) m.abi = abi_of(a);
  if (const Value& d = field(root, "declaration"); !d.is_null()) m.declaration = declaration_of(d);
  m.problem = text(root, "problem");
  return m;
}

ManifestCheck check_manifest(const std::filesystem::path& library) {
  const auto file = manifest_path_for(library);
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return {ManifestState::missing, "no manifest " + file.filename().string(), {}};
  PluginManifest m;
  try {
    m = read_manifest(file);
  } catch (const std::exception& e) {
    return {ManifestState::unreadable, "manifest " + file.filename().string() + " is unreadable: " + e.what(), {}};
  }
  const auto size = std::filesystem::file_size(library, ec);
  if (ec || size != m.size)
    return {ManifestState::stale, "manifest " + file.filename().string() + " is stale: the library's size differs", {}};
  std::string hash;
  try {
    hash = sha256_file(library);
  } catch (const std::exception& e) {
    return {ManifestState::stale, "cannot hash the library: " + std::string(e.what()), {}};
  }
  if (hash != m.sha256)
    return {ManifestState::stale, "manifest " + file.filename().string() + " is stale: the library's SHA-256 differs", {}};
  return {ManifestState::ok, "", std::move(m)};
}

std::optional<std::string> declaration_difference(const PluginInfo& a, const PluginInfo& b) {
  if (a.struct_size != b.struct_size) return std::string("struct_size");
  if (a.name != b.name) return std::string("name");
  if (a.kind != b.kind) return std::string("kind");
  if (a.version != b.version) return std::string("version");
  if (a.summary != b.summary) return std::string("summary");
  if (a.doc != b.doc) return std::string("doc");
  if (a.needs_model != b.needs_model) return std::string("needs_model");
  if (a.needs_display != b.needs_display) return std::string("needs_display");
  if (auto d = ports_difference(a.inputs, b.inputs, "input")) return d;
  if (auto d = ports_difference(a.outputs, b.outputs, "output")) return d;
  if (a.params.size() != b.params.size()) return std::string("parameters");
  for (std::size_t i = 0; i < a.params.size(); ++i)
    if (auto d = param_difference(a.params[i], b.params[i])) return d;
  return std::nullopt;
}

}  // namespace kinelab::host
