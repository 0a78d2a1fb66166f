#pragma once
/// \file
/// Errors in a pipeline config, each with the file, line and column it is about.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace kinelab::host {

/// Where in a config something was written. line/column are 1-based; 0 when unknown
/// (e.g. a value given with --set).
struct SourceLocation {
  std::filesystem::path file;  ///< the config (or model) file
  int line = 0;                ///< 1-based line
  int column = 0;              ///< 1-based column
  std::string origin;          ///< set instead of a line for values from the command line, e.g. "--set recon.min_cameras"
};

/// One problem found while checking a config.
struct Diagnostic {
  SourceLocation where;
  std::string message;
  /// "file:line:column: error: message" (or "--set x.y: error: message").
  std::string text() const;
};

/// Thrown when a config cannot be run; carries every problem found (at least one).
/// The CLI prints each on its own line and exits with status 2.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<Diagnostic> diagnostics);
  ConfigError(SourceLocation where, const std::string& message);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

/// Collects diagnostics, then throws them all at once.
class DiagnosticSink {
 public:
  void error(SourceLocation where, std::string message) {
    diagnostics_.push_back({std::move(where), std::move(message)});
  }
  bool empty() const { return diagnostics_.empty(); }
  /// Everything collected so far.
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  /// Throws ConfigError when any error was collected: command-line problems first, then by
  /// file (in the order files were first mentioned), line and column.
  void throw_if_any() const;

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace kinelab::host
