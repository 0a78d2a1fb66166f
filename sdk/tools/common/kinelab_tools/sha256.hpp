#pragma once
/// \file
/// SHA-256 (FIPS 180-4): the config hash and artifact checksums in run.json (host) and the
/// library hash in plugin manifests (kinelab-manifest writes it, the host checks it).

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace kinelab::tools {

/// Incremental SHA-256. Uses the x86 SHA extensions when the processor has them (about
/// 2 GB/s instead of 0.2 GB/s; hashing every artifact must not cost more than writing it).
class Sha256 {
 public:
  /// `allow_hardware` false forces the portable code (tests compare both).
  explicit Sha256(bool allow_hardware = true);
  /// True when this processor has the SHA extensions kinelab uses.
  static bool hardware_available();
  void update(const void* data, std::size_t size);
  void update(std::string_view s) { update(s.data(), s.size()); }
  /// Lower-case hex digest; the object cannot be updated afterwards.
  std::string hex();

 private:
  void blocks(const std::uint8_t* p, std::size_t count);
  bool hardware_;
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
