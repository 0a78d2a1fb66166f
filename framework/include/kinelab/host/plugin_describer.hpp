#pragma once
/// \file
/// Human, Markdown and JSON descriptions of plugins, all generated from the plugins' own
/// declarations (so `docs/plugins.md` cannot drift from the code).

#include <string>
#include <vector>

#include "kinelab/host/plugin_registry.hpp"

namespace kinelab::host {

/// Plain-text description for `kinelab describe NAME`.
std::string describe_text(const LoadedPlugin& plugin);
/// Markdown section for one plugin (`kinelab describe NAME --markdown`).
std::string describe_markdown(const PluginInfo& info);
/// The whole reference (`kinelab describe --all --markdown`): every plugin, grouped by kind.
std::string reference_markdown(const std::vector<const LoadedPlugin*>& plugins);
/// JSON object for one plugin (`describe --json`, `plugins --json`).
std::string describe_json(const LoadedPlugin& plugin);
/// `kinelab plugins --json`: plugins and refused libraries.
std::string plugins_json(const PluginRegistry& registry);

}  // namespace kinelab::host
