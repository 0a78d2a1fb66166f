#pragma once
// The JSON text of a plugin manifest (format in docs/architecture.md, "Plugin manifests and
// lazy loading"): what ties it to its library, the library's ABI record and its declaration.
#include <cstdint>
#include <optional>
#include <string>

#include <kinelab/plugin.hpp>

namespace kinelab::tools {

/// Everything one manifest holds.
struct ManifestContents {
  std::string file;                       ///< the library's file name (informative)
  std::uintmax_t size = 0;                ///< the library's size in bytes
  std::string sha256;                     ///< hex SHA-256 of the library's bytes
  std::optional<AbiRecord> abi;           ///< its kinelab_abi record, when it has one
  const PluginInfo* declaration = nullptr;  ///< nullptr when it could not be read
  std::string problem;                    ///< why there is no declaration
};

/// Version of the manifest format; the host reads only this version.
inline constexpr int kManifestFormat = 1;

/// Why `info` cannot be written losslessly as JSON (a default that is not a finite
/// number), or nothing.
std::optional<std::string> unwritable(const PluginInfo& info);

/// The manifest as JSON text (one object, newline at the end).
std::string manifest_json(const ManifestContents& m);

}  // namespace kinelab::tools
