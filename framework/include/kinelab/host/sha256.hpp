#pragma once
/// \file
/// SHA-256 (FIPS 180-4), for the config hash and artifact checksums in run.json.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace kinelab::host {

/// Incremental SHA-256.
class Sha256 {
 public:
  Sha256();
  void update(const void* data, std::size_t size);
  void update(std::string_view s) { update(s.data(), s.size()); }
  /// Lower-case hex digest; the object cannot be updated afterwards.
  std::string hex();

 private:
  void block(const std::uint8_t* p);
  std::uint32_t h_[8];
  std::uint8_t buf_[64];
  std::size_t buf_len_ = 0;
  std::uint64_t total_ = 0;
};

/// Hex SHA-256 of a string.
std::string sha256_hex(std::string_view data);
/// Hex SHA-256 of a file's bytes; throws std::runtime_error when it cannot be read.
std::string sha256_file(const std::filesystem::path& file);

}  // namespace kinelab::host
