#pragma once
/// \file
/// Finding, checking and loading plugin libraries.

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <kinelab/plugin.hpp>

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

/// A loaded, checked plugin. Holding it keeps its library loaded.
struct LoadedPlugin {
  std::shared_ptr<const Plugin> plugin;      ///< its deleter keeps the library alive
  std::shared_ptr<boost::dll::shared_library> library;
  std::filesystem::path file;                ///< the library file
  SearchOrigin origin = SearchOrigin::invalid;
  AbiRecord abi{};                           ///< the record it exported
  const PluginInfo& info() const { return plugin->info(); }
};

/// A library that was found but not loaded, with the one-line reason.
struct RefusedLibrary {
  std::filesystem::path file;
  std::string reason;
  /// "<file>: refused: <reason>"
  std::string text() const { return file.string() + ": refused: " + reason; }
};

/// The plugins of one host session. Libraries stay loaded while the registry (or any
/// plugin, stage or object obtained from it) lives.
class PluginRegistry {
 public:
  PluginRegistry();
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  /// Scans every `kinelab-*.so` in `path.dir` (not recursive), in name order. A missing
  /// folder is recorded as a refusal only when it came from a config or the command line.
  void scan(const SearchPath& path);

  /// The plugin called `name`; nullptr when unknown or refused because two libraries
  /// provide it (see conflict()).
  const LoadedPlugin* find(const std::string& name) const;
  /// When two libraries provide `name`: both files.
  std::optional<std::pair<std::filesystem::path, std::filesystem::path>> conflict(const std::string& name) const;
  /// All loadable plugins, by name.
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
  void load(const std::filesystem::path& file, SearchOrigin origin);

  std::map<std::string, LoadedPlugin> plugins_;
  std::map<std::string, std::pair<std::filesystem::path, std::filesystem::path>> conflicts_;
  std::vector<RefusedLibrary> refused_;
  std::vector<SearchPath> searched_;
  std::vector<std::filesystem::path> loaded_files_;
};

/// "bundle", "KINELAB_PLUGIN_PATH", "config plugin_paths", "--plugin-path".
const char* to_string(SearchOrigin origin);

/// Problems in a plugin's own declaration (bad name, invalid kind, a default of the wrong
/// type, ...); empty when it is well formed.
std::vector<std::string> check_declaration(const PluginInfo& info);

}  // namespace kinelab::host
