#include "kinelab/plugin.hpp"

namespace kinelab {

// Out-of-line destructors: the key functions that put these classes' vtables and
// type_info in the SDK library, shared by host and plugins (dynamic_cast, catch by type).
Logger::~Logger() = default;
StageContext::~StageContext() = default;
Stage::~Stage() = default;
Plugin::~Plugin() = default;

void StageContext::progress(double, std::string_view) {}
bool StageContext::stop_requested() const { return false; }
bool StageContext::display_available() const { return false; }

std::string_view to_string(PluginKind kind) {
  switch (kind) {
    case PluginKind::invalid: return "invalid";
    case PluginKind::input: return "input";
    case PluginKind::calibration: return "calibration";
    case PluginKind::synchronisation: return "synchronisation";
    case PluginKind::reconstruction: return "reconstruction";
    case PluginKind::conditioning: return "conditioning";
    case PluginKind::metric: return "metric";
    case PluginKind::events: return "events";
    case PluginKind::renderer: return "renderer";
    case PluginKind::exporter: return "exporter";
  }
  return "invalid";
}

const std::vector<Data>& Inputs::port(std::string_view name) const {
  static const std::vector<Data> empty;
  for (const auto& [n, v] : ports_)
    if (n == name) return v;
  return empty;
}

void Inputs::add(const std::string& port, Data value) {
  for (auto& [n, v] : ports_)
    if (n == port) {
      v.push_back(std::move(value));
      return;
    }
  ports_.emplace_back(port, std::vector<Data>{std::move(value)});
}

void Outputs::add_data(const std::string& port, Data value) { items_.emplace_back(port, std::move(value)); }

}  // namespace kinelab
