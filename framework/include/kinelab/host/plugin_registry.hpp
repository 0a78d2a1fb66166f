#pragma once
/// \file
/// Finding, checking and loading plugin libraries. A scan reads each library's manifest
/// (plugin_manifest.hpp) instead of loading it; a library is loaded only when its plugin is
/// used (find()), or at scan time when its manifest cannot stand in for it, or when every
/// library is to be loaded (KINELAB_LOAD_ALL=1). See docs/architecture.md.

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <kinelab/plugin.hpp>

#include "kinelab/host/plugin_manifest.hpp"

namespace boost::dll {
class shared_library;
}

namespace kinelab::host {

/// Where a plugin folder came from, for messages.
enum class SearchOrigin { invalid = 0, bundle, environment, config, command_line };

/// A plugin folder to scan.
struct SearchPath {
  std::filesystem::path dir;
  SearchOrigin origin = SearchOrigin::invalid;
};

/// A checked plugin: declared by its manifest, and loaded once it is used (find()).
/// Holding a loaded one keeps its library loaded.
struct LoadedPlugin {
  std::shared_ptr<const Plugin> plugin;      ///< null until loaded; its deleter keeps the library alive
  std::shared_ptr<boost::dll::shared_library> library;
  std::filesystem::path file;                ///< the library file
  SearchOrigin origin = SearchOrigin::invalid;
  AbiRecord abi{};                           ///< the record it exported (from the manifest until loaded)
  PluginInfo declared;                       ///< the manifest's declaration, used until loaded
  /// The library's SHA-256 when the scan computed it (to check its manifest), else empty;
  /// run fingerprints use it instead of hashing the library a second time.
  std::string sha256;
  /// One line when the manifest could not stand in for the library (missing, unreadable,
  /// stale, or its declaration differs from the library's); empty otherwise.
  std::string manifest_note;
  /// Loaded, and its declaration differs from what its manifest said (a stale manifest the
  /// size and hash could not reveal); manifest_note says where.
  bool manifest_differs = false;
  bool loaded() const { return plugin != nullptr; }
  /// The library's own declaration once loaded, the manifest's before.
  const PluginInfo& info() const { return plugin ? plugin->info() : declared; }
};

/// A library that was found but not loaded, with the one-line reason.
struct RefusedLibrary {
  std::filesystem::path file;
  std::string reason;
  std::string plugin;  ///< the plugin's name when its manifest gave it, else empty
  /// "<file>: refused: <reason>"
  std::string text() const { return file.string() + ": refused: " + reason; }
};

/// The plugins of one host session. Libraries stay loaded while the registry (or any
/// plugin, stage or object obtained from it) lives.
class PluginRegistry {
 public:
  /// Which libraries a scan loads.
  enum class LoadPolicy {
    lazy,  ///< only those whose manifest cannot stand in for them; the rest when used
    all,   ///< every library, at scan time (checks every manifest; a debugging aid)
  };
  /// `all` when the environment sets KINELAB_LOAD_ALL=1, else `lazy`.
  static LoadPolicy policy_from_environment();

  explicit PluginRegistry(LoadPolicy policy = policy_from_environment());
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  /// Scans every `kinelab-*.so` in `path.dir` (not recursive), in name order. A missing
  /// folder is recorded as a refusal only when it came from a config or the command line.
  void scan(const SearchPath& path);

  /// The plugin called `name`, its library loaded (and checked: ABI record first, then the
  /// factory and the declaration, compared with the manifest's); nullptr when unknown,
  /// provided by two libraries (see conflict()) or refused when loaded (see refusal_for()).
  /// Loading is a cache of the registry's view of the folders, hence const.
  const LoadedPlugin* find(const std::string& name) const;
  /// The plugin called `name` as declared, without loading its library.
  const LoadedPlugin* declared(const std::string& name) const;
  /// The refusal of the library that provides `name` (known from its manifest, or from its
  /// file name kinelab-<family>_<name>.so or kinelab-<prefix>_<family>_<name>.so), or nullptr.
  const RefusedLibrary* refusal_for(const std::string& name) const;
  /// When two libraries provide `name`: both files.
  std::optional<std::pair<std::filesystem::path, std::filesystem::path>> conflict(const std::string& name) const;
  /// All plugins found and not refused so far, by name (their libraries are not loaded).
  std::vector<const LoadedPlugin*> plugins() const;
  /// All plugin names (for "did you mean").
  std::vector<std::string> names() const;
  /// Libraries found but refused, in scan order.
  const std::vector<RefusedLibrary>& refused() const { return refused_; }
  /// The folders scanned, in order.
  const std::vector<SearchPath>& searched() const { return searched_; }

  /// The default search folders: the bundle next to the executable
  /// (<exe dir>/../lib/kinelab/plugins), then each entry of KINELAB_PLUGIN_PATH.
  static std::vector<SearchPath> default_search_paths();

 private:
  /// `file`: canonical; `checked_dir`: the scanned folder (canonical) whose permissions were
  /// checked, or empty.
  void add_library(const std::filesystem::path& file, const std::filesystem::path& checked_dir, SearchOrigin origin);
  void add_loaded(const std::filesystem::path& file, SearchOrigin origin, std::string manifest_note);
  void add_plugin(LoadedPlugin entry);
  void refuse(const std::filesystem::path& file, std::string reason, std::string plugin = {}) const;

  LoadPolicy policy_;
  // mutable: find() loads libraries on first use and records what it finds.
  mutable std::map<std::string, LoadedPlugin> plugins_;
  std::map<std::string, std::pair<std::filesystem::path, std::filesystem::path>> conflicts_;
  mutable std::vector<RefusedLibrary> refused_;
  std::vector<SearchPath> searched_;
  std::vector<std::filesystem::path> loaded_files_;
};

/// "bundle", "KINELAB_PLUGIN_PATH", "config plugin_paths", "--plugin-path".
const char* to_string(SearchOrigin origin);

/// Problems in a plugin's own declaration (bad name, invalid kind, a default of the wrong
/// type, ...); empty when it is well formed.
std::vector<std::string> check_declaration(const PluginInfo& info);

}  // namespace kinelab::host
