#pragma once
// Shared by the libFuzzer targets: the input as text, and as a file for readers that take a
// path. Readers refuse bad input by throwing std::runtime_error (kinelab::Error,
// ConfigError); that is the expected outcome, so the targets catch exactly that. Anything
// else (a crash, a sanitizer report, std::bad_alloc, std::length_error, std::out_of_range,
// a timeout, more than -rss_limit_mb) is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace kinelab_fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Writes the input to one per-process file (named with `suffix`, e.g. ".yaml") and returns
/// its path; each call replaces the previous content.
inline std::filesystem::path as_file(const std::uint8_t* data, std::size_t size, const char* suffix) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("kinelab-fuzz-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / (std::string("input") + suffix);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  return file;
}

}  // namespace kinelab_fuzz
