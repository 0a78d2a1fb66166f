#include "kinelab/host/plugin_registry.hpp"

#include <dlfcn.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <regex>
#include <set>
#include <string_view>

#include <boost/dll/shared_library.hpp>
#include <boost/dll/runtime_symbol_info.hpp>

#include "kinelab/host/param_checker.hpp"

namespace kinelab::host {
namespace {

bool is_plugin_file(const std::filesystem::path& p) {
  const auto name = p.filename().string();
  return name.rfind("kinelab-", 0) == 0 && p.extension() == ".so";
}

// Why `path` (a plugin folder or library) must not be trusted, or "" when it may: anyone
// who can write it, or owns it, can put code into every run. Checks the file itself (a
// symbolic link is followed: the library that would be loaded).
std::string unsafe_permissions(const std::filesystem::path& path, const char* what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {};  // a missing path is reported elsewhere
  char mode[8];
  std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
  const bool dir = S_ISDIR(st.st_mode);
  if (st.st_uid != ::getuid() && st.st_uid != 0)
    return std::string(what) + " is owned by user " + std::to_string(st.st_uid) + ", neither you nor root; fix: chown " +
           std::to_string(::getuid()) + " " + path.string() + (dir ? " (or use a folder of your own)" : "");
  if (st.st_mode & (S_IWGRP | S_IWOTH))
    return std::string(what) + " is writable by " + ((st.st_mode & S_IWOTH) ? "other users" : "its group") +
           " (mode " + mode + "), so anyone who can write it can run code in kinelab; fix: chmod go-w " + path.string();
  return {};
}

std::string join_problems(const std::vector<std::string>& problems) {
  std::string all;
  for (const auto& p : problems) all += (all.empty() ? "" : "; ") + p;
  return all;
}

std::string difference_note(const std::string& what) {
  return "manifest " + std::string("declares ") + what +
         " differently from the library; the library's declaration is used (rebuild the plugin: "
         "kinelab_add_plugin() writes its manifest)";
}

/// A library opened and checked, or why it is refused.
struct Opened {
  std::shared_ptr<const Plugin> plugin;
  std::shared_ptr<boost::dll::shared_library> library;
  AbiRecord abi{};
  std::string refusal;  ///< empty when loaded
};

Opened refused(std::string why) {
  Opened o;
  o.refusal = std::move(why);
  return o;
}

// Loads `file` and checks it in the order that runs no plugin code before its ABI record
// is accepted: the record, the factory, the plugin, its declaration.
Opened open_library(const std::filesystem::path& file) {
  auto lib = std::make_shared<boost::dll::shared_library>();
  boost::dll::fs::error_code ec;
  lib->load(file, ec, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  if (ec) {
    // Boost.DLL's error code does not carry dlerror()'s text (the undefined symbol, the
    // missing dependency); ask the loader once more for it.
    std::string why = ec.message();
    ::dlerror();
    if (void* h = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL)) ::dlclose(h);
    else if (const char* e = ::dlerror()) why = e;
    return refused("cannot load the library: " + why);
  }
  // 1. The ABI record, before anything in the library is called.
  if (!lib->has("kinelab_abi"))
    return refused("no kinelab_abi record (not built with KINELAB_PLUGIN from the kinelab SDK)");
  const auto& raw = lib->get<const AbiRecord>("kinelab_abi");
  // Only the first two fields are guaranteed in every record version.
  if (raw.magic != kAbiMagic) return refused("its kinelab_abi record has a wrong magic number (not a kinelab plugin)");
  AbiRecord record{};
  std::memcpy(&record, &raw, std::min<std::size_t>(sizeof record, raw.record_size));
  if (auto why = abi_mismatch(record, current_abi_record())) return refused(*why);
  // 2. The factory.
  if (!lib->has("kinelab_create_plugin"))
    return refused("no kinelab_create_plugin factory (use KINELAB_PLUGIN(YourPlugin) in one source file)");
  std::unique_ptr<Plugin> raw_plugin;
  try {
    auto& factory = lib->get_alias<PluginFactory>("kinelab_create_plugin");
    raw_plugin = factory();
  } catch (const std::exception& e) {
    return refused(std::string("its plugin constructor threw: ") + e.what());
  } catch (...) {
    return refused("its plugin constructor threw a non-standard exception");
  }
  if (!raw_plugin) return refused("its factory returned no plugin");
  // The deleter holds the library: the plugin can never outlive its code.
  std::shared_ptr<const Plugin> plugin(raw_plugin.release(), [lib](const Plugin* p) { delete p; });
  std::vector<std::string> problems;
  try {
    problems = check_declaration(plugin->info());
  } catch (const std::exception& e) {
    problems.push_back(std::string("info() threw: ") + e.what());
  }
  if (!problems.empty()) return refused("invalid plugin declaration: " + join_problems(problems));
  Opened o;
  o.plugin = std::move(plugin);
  o.library = std::move(lib);
  o.abi = record;
  return o;
}

}  // namespace

PluginRegistry::LoadPolicy PluginRegistry::policy_from_environment() {
  const char* v = std::getenv("KINELAB_LOAD_ALL");
  return v && std::string_view(v) == "1" ? LoadPolicy::all : LoadPolicy::lazy;
}

const char* to_string(SearchOrigin origin) {
  switch (origin) {
    case SearchOrigin::invalid: return "invalid";
    case SearchOrigin::bundle: return "bundle";
    case SearchOrigin::environment: return "KINELAB_PLUGIN_PATH";
    case SearchOrigin::config: return "config plugin_paths";
    case SearchOrigin::command_line: return "--plugin-path";
  }
  return "invalid";
}

PluginRegistry::PluginRegistry(LoadPolicy policy) : policy_(policy) {}

PluginRegistry::~PluginRegistry() {
  // Plugins first, then libraries: a plugin's destructor lives in its library.
  plugins_.clear();
}

std::vector<SearchPath> PluginRegistry::default_search_paths() {
  std::vector<SearchPath> out;
  std::error_code ec;
  const auto exe = boost::dll::program_location(ec);
  if (!ec) out.push_back({exe.parent_path().parent_path() / "lib" / "kinelab" / "plugins", SearchOrigin::bundle});
  if (const char* env = std::getenv("KINELAB_PLUGIN_PATH")) {
    std::string s(env);
    std::size_t start = 0;
    while (start <= s.size()) {
      const auto end = s.find(':', start);
      const auto part = s.substr(start, end == std::string::npos ? std::string::npos : end - start);
      // Empty entries are skipped: an empty entry must not mean "the current directory".
      if (!part.empty()) out.push_back({std::filesystem::absolute(part), SearchOrigin::environment});
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
  return out;
}

void PluginRegistry::scan(const SearchPath& path) {
  searched_.push_back(path);
  std::error_code ec;
  if (!std::filesystem::is_directory(path.dir, ec)) {
    if (path.origin == SearchOrigin::config || path.origin == SearchOrigin::command_line ||
        path.origin == SearchOrigin::environment)
      refuse(path.dir, std::string("plugin folder from ") + to_string(path.origin) + " does not exist");
    return;
  }
  if (auto why = unsafe_permissions(path.dir, "the plugin folder"); !why.empty()) {
    refuse(path.dir, why + "; no plugin in it is loaded");
    return;
  }
  // The folder is resolved once; only a library that is a symbolic link is resolved on its
  // own (a few system calls per path component, dear on a virtual machine).
  std::error_code cec;
  const auto dir = std::filesystem::weakly_canonical(path.dir, cec);
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(path.dir, ec))
    if (entry.is_regular_file() && is_plugin_file(entry.path())) {
      std::error_code fec;
      files.push_back(entry.is_symlink() || cec ? std::filesystem::weakly_canonical(entry.path(), fec)
                                                : dir / entry.path().filename());
    }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) add_library(f, cec ? std::filesystem::path() : dir, path.origin);
}

void PluginRegistry::add_library(const std::filesystem::path& file, const std::filesystem::path& checked_dir,
                                 SearchOrigin origin) {
  // The same folder listed twice (bundle and KINELAB_PLUGIN_PATH) is not a duplicate.
  if (std::find(loaded_files_.begin(), loaded_files_.end(), file) != loaded_files_.end()) return;
  loaded_files_.push_back(file);
  if (auto why = unsafe_permissions(file, "the library"); !why.empty()) return refuse(file, why);
  // A symbolic link in a plugin folder: the folder that holds the real library counts too.
  if (file.parent_path() != checked_dir)
    if (auto why = unsafe_permissions(file.parent_path(), "the folder of the library"); !why.empty())
      return refuse(file, why);

  auto check = check_manifest(file);
  const std::string fix = "; the library was loaded to read its declaration (rebuild the plugin: "
                          "kinelab_add_plugin() writes its manifest)";
  if (check.state != ManifestState::ok) return add_loaded(file, origin, check.why + fix);
  PluginManifest& m = *check.manifest;
  // The tool found no record or could not read the declaration: loading the library gives
  // the exact refusal (it runs no plugin code before the ABI check).
  if (!m.abi || !m.declaration) return add_loaded(file, origin, "");
  if (m.abi->magic != kAbiMagic) return refuse(file, "its kinelab_abi record has a wrong magic number (not a kinelab plugin)");
  if (auto why = abi_mismatch(*m.abi, current_abi_record())) return refuse(file, *why, m.declaration->name);
  if (auto problems = check_declaration(*m.declaration); !problems.empty())
    return refuse(file, "invalid plugin declaration: " + join_problems(problems), m.declaration->name);
  if (policy_ == LoadPolicy::all) {
    add_loaded(file, origin, "");
    // Loaded anyway: compare what the manifest said with what the library declares.
    for (auto& [name, p] : plugins_)
      if (p.file == file) {
        if (auto d = declaration_difference(*m.declaration, p.info())) p.manifest_note = difference_note(*d);
        if (name != m.declaration->name && p.manifest_note.empty()) p.manifest_note = difference_note("name");
        p.manifest_differs = !p.manifest_note.empty();
      }
    return;
  }
  LoadedPlugin entry;
  entry.file = file;
  entry.origin = origin;
  entry.abi = *m.abi;
  entry.declared = std::move(*m.declaration);
  entry.sha256 = m.sha256;  // check_manifest found the library's bytes to have this hash
  add_plugin(std::move(entry));
}

void PluginRegistry::add_loaded(const std::filesystem::path& file, SearchOrigin origin, std::string manifest_note) {
  Opened o = open_library(file);
  if (!o.refusal.empty()) return refuse(file, o.refusal);
  LoadedPlugin entry;
  entry.plugin = std::move(o.plugin);
  entry.library = std::move(o.library);
  entry.file = file;
  entry.origin = origin;
  entry.abi = o.abi;
  entry.manifest_note = std::move(manifest_note);
  add_plugin(std::move(entry));
}

void PluginRegistry::add_plugin(LoadedPlugin entry) {
  const std::string name = entry.info().name;
  const auto& file = entry.file;
  if (auto c = conflicts_.find(name); c != conflicts_.end()) {
    refuse(file, "plugin '" + name + "' is also provided by " + c->second.first.string() + " and " +
                     c->second.second.string(), name);
    return;
  }
  if (auto existing = plugins_.find(name); existing != plugins_.end()) {
    conflicts_[name] = {existing->second.file, file};
    refuse(file, "duplicate plugin name '" + name + "': also provided by " + existing->second.file.string() +
                     "; both are refused, remove one", name);
    plugins_.erase(existing);
    return;
  }
  plugins_.emplace(name, std::move(entry));
}

void PluginRegistry::refuse(const std::filesystem::path& file, std::string reason, std::string plugin) const {
  refused_.push_back({file, std::move(reason), std::move(plugin)});
}

const LoadedPlugin* PluginRegistry::find(const std::string& name) const {
  auto it = plugins_.find(name);
  if (it == plugins_.end()) return nullptr;
  LoadedPlugin& p = it->second;
  if (p.loaded()) return &p;
  // First use: load the library, with every check of a scan-time load.
  Opened o = open_library(p.file);
  if (!o.refusal.empty()) {
    const auto file = p.file;
    plugins_.erase(it);
    refuse(file, o.refusal, name);
    return nullptr;
  }
  if (auto d = declaration_difference(p.declared, o.plugin->info())) {
    p.manifest_note = difference_note(*d);
    p.manifest_differs = true;
  }
  p.plugin = std::move(o.plugin);
  p.library = std::move(o.library);
  p.abi = o.abi;
  if (p.plugin->info().name != name) {
    // The manifest named another plugin than the library holds: `name` does not exist.
    refuse(p.file, "its manifest declares plugin '" + name + "' but the library holds '" + p.plugin->info().name +
                       "' (rebuild the plugin: kinelab_add_plugin() writes its manifest)", name);
    plugins_.erase(it);
    return nullptr;
  }
  return &p;
}

const LoadedPlugin* PluginRegistry::declared(const std::string& name) const {
  auto it = plugins_.find(name);
  return it == plugins_.end() ? nullptr : &it->second;
}

const RefusedLibrary* PluginRegistry::refusal_for(const std::string& name) const {
  for (const auto& r : refused_)
    if (r.plugin == name) return &r;
  // kinelab_add_plugin(<target>) names the file kinelab-<target>.so, and targets are
  // <family>_<name> (reconstruct_dlt) or end with it (host_fixture_wrong_abi).
  std::string target = name;
  std::replace(target.begin(), target.end(), '.', '_');
  for (const auto& r : refused_) {
    if (!r.plugin.empty()) continue;
    const std::string stem = r.file.stem().string();
    if (stem == "kinelab-" + target ||
        (stem.size() > target.size() && stem.compare(stem.size() - target.size(), target.size(), target) == 0 &&
         stem[stem.size() - target.size() - 1] == '_' && stem.rfind("kinelab-", 0) == 0))
      return &r;
  }
  return nullptr;
}

std::optional<std::pair<std::filesystem::path, std::filesystem::path>> PluginRegistry::conflict(
    const std::string& name) const {
  auto it = conflicts_.find(name);
  if (it == conflicts_.end()) return std::nullopt;
  return it->second;
}

std::vector<const LoadedPlugin*> PluginRegistry::plugins() const {
  std::vector<const LoadedPlugin*> out;
  for (const auto& [n, p] : plugins_) out.push_back(&p);
  return out;
}

std::vector<std::string> PluginRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& [n, p] : plugins_) out.push_back(n);
  return out;
}

std::vector<std::string> check_declaration(const PluginInfo& info) {
  std::vector<std::string> problems;
  // The declaration's own layout size, set by its default member initializer (plugin.hpp).
  if (info.struct_size != sizeof(PluginInfo)) {
    problems.push_back("its PluginInfo is " + std::to_string(info.struct_size) + " bytes, this host's " +
                       std::to_string(sizeof(PluginInfo)) + " (rebuild it against this SDK; keep struct_size's default)");
    return problems;  // the other fields cannot be trusted
  }
  static const std::regex name_re(R"([a-z][a-z0-9_]*\.[a-z][a-z0-9_]*)");
  if (!std::regex_match(info.name, name_re))
    problems.push_back("name '" + info.name + "' must be 'family.name' in lower case");
  if (info.kind == PluginKind::invalid) problems.push_back("kind is not set");
  if (info.version.empty()) problems.push_back("version is empty");
  if (info.summary.empty()) problems.push_back("summary is empty");
  std::set<std::string> seen;
  for (const auto& p : info.params) {
    if (!seen.insert(p.name).second) problems.push_back("parameter '" + p.name + "' declared twice");
    if (p.type == ParamType::invalid) problems.push_back("parameter '" + p.name + "' has no type");
    if (p.doc.empty()) problems.push_back("parameter '" + p.name + "' has no doc");
    if (p.type == ParamType::choice && p.choices_.empty())
      problems.push_back("choice parameter '" + p.name + "' lists no choices");
    if (p.default_ && p.required_) problems.push_back("parameter '" + p.name + "' is required and has a default");
    if (p.default_) {
      if (auto why = check_param_value(p, *p.default_)) problems.push_back("default of '" + p.name + "': " + *why);
    }
  }
  auto check_ports = [&](const std::vector<PortSpec>& ports, const char* what) {
    std::set<std::string> names;
    for (const auto& port : ports) {
      if (!names.insert(port.name).second) problems.push_back(std::string(what) + " port '" + port.name + "' declared twice");
      if (port.kind == DataKind::invalid) problems.push_back(std::string(what) + " port '" + port.name + "' has no data kind");
      if (port.count == Multiplicity::invalid) problems.push_back(std::string(what) + " port '" + port.name + "' has no multiplicity");
    }
  };
  check_ports(info.inputs, "input");
  check_ports(info.outputs, "output");
  return problems;
}

}  // namespace kinelab::host
