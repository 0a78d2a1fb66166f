#pragma once
/// \file
/// Plugin manifests: kinelab-foo.manifest.json beside kinelab-foo.so, written at build time
/// by the SDK's kinelab-manifest tool (sdk/tools/manifest). The host reads a plugin's
/// declaration and ABI record from it without loading the library; the library's size and
/// SHA-256 tie the manifest to the exact bytes it describes.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <kinelab/plugin.hpp>

namespace kinelab::host {

/// What a manifest says about its library.
struct PluginManifest {
  std::uintmax_t size = 0;               ///< the library's size in bytes
  std::string sha256;                    ///< hex SHA-256 of the library
  std::optional<AbiRecord> abi;          ///< its ABI record (none: the tool found none)
  std::optional<PluginInfo> declaration;  ///< none: the tool could not read it
  std::string problem;                   ///< why there is no declaration
};

/// Whether a library's manifest can stand in for loading it.
enum class ManifestState {
  ok,          ///< read, and it matches the library's size and SHA-256
  missing,     ///< no manifest file
  unreadable,  ///< not a manifest this host reads (syntax, format version, a field)
  stale,       ///< describes other bytes (size or SHA-256 differ)
};

/// The outcome of looking for a library's manifest.
struct ManifestCheck {
  ManifestState state = ManifestState::missing;
  std::string why;                          ///< one line, for anything but ok
  std::optional<PluginManifest> manifest;   ///< set when ok
};

/// kinelab-foo.so -> kinelab-foo.manifest.json in the same folder.
std::filesystem::path manifest_path_for(const std::filesystem::path& library);

/// Reads `library`'s manifest and checks it against the library's size and SHA-256.
ManifestCheck check_manifest(const std::filesystem::path& library);

/// Reads a manifest file; throws std::runtime_error with a one-line reason.
PluginManifest read_manifest(const std::filesystem::path& manifest_file);

/// The first difference between a manifest's declaration and the library's own, as
/// "parameter 'x' default" or "summary"; nothing when they are the same.
std::optional<std::string> declaration_difference(const PluginInfo& manifest, const PluginInfo& library);

}  // namespace kinelab::host
