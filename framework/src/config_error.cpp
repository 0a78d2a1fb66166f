#include "kinelab/host/config_error.hpp"

#include <algorithm>

namespace kinelab::host {

std::string Diagnostic::text() const {
  std::string prefix;
  if (!where.origin.empty()) {
    prefix = where.origin;
  } else {
    prefix = where.file.string();
    if (where.line > 0) prefix += ":" + std::to_string(where.line) + ":" + std::to_string(where.column);
  }
  return prefix + ": error: " + message;
}

ConfigError::ConfigError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(diagnostics.empty() ? "config error" : diagnostics.front().text()),
      diagnostics_(std::move(diagnostics)) {}

ConfigError::ConfigError(SourceLocation where, const std::string& message)
    : ConfigError(std::vector<Diagnostic>{{std::move(where), message}}) {}

void DiagnosticSink::throw_if_any() const {
  if (diagnostics_.empty()) return;
  auto sorted = diagnostics_;
  // Files in the order they were first mentioned (the config before the body model it
  // names, so "cannot use body model X:" precedes X's own errors), not by path name.
  std::vector<std::filesystem::path> files;
  for (const auto& d : diagnostics_)
    if (std::find(files.begin(), files.end(), d.where.file) == files.end()) files.push_back(d.where.file);
  auto rank = [&](const std::filesystem::path& f) { return std::find(files.begin(), files.end(), f) - files.begin(); };
  std::stable_sort(sorted.begin(), sorted.end(), [&](const Diagnostic& a, const Diagnostic& b) {
    // Command-line problems first, then by file and position.
    if (a.where.origin.empty() != b.where.origin.empty()) return !a.where.origin.empty();
    if (a.where.file != b.where.file) return rank(a.where.file) < rank(b.where.file);
    if (a.where.line != b.where.line) return a.where.line < b.where.line;
    return a.where.column < b.where.column;
  });
  throw ConfigError(std::move(sorted));
}

}  // namespace kinelab::host
