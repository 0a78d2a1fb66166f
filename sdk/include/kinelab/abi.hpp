#pragma once
/// \file
/// The ABI record every kinelab plugin exports. The host reads it *before* it calls
/// anything in the library (the OBS model) and refuses a library built for an SDK version
/// this host cannot load (see abi_mismatch), another compiler, C++ library ABI or Eigen
/// configuration.

#include <cstdint>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "kinelab/sdk_export.hpp"
#include "kinelab/sdk_version.hpp"

namespace kinelab {

inline constexpr std::uint32_t kAbiMagic = 0x424C4E4Bu;  // "KNLB" little-endian
inline constexpr std::uint32_t kAbiRecordVersion = 1;

/// Plain C layout so the host can read it from any library without running its code.
/// New fields are only ever appended; `record_size` tells the host how much is there.
struct AbiRecord {
  std::uint32_t magic;           ///< kAbiMagic
  std::uint32_t record_size;     ///< sizeof(AbiRecord) as the plugin was compiled
  std::uint32_t record_version;  ///< kAbiRecordVersion
  std::uint32_t sdk_major;       ///< KINELAB_SDK_VERSION_MAJOR the plugin was built with
  std::uint32_t sdk_minor;
  std::uint32_t sdk_patch;
  char compiler_id[16];          ///< "GNU" or "Clang"
  std::uint32_t compiler_major;  ///< e.g. 12 for g++ 12
  std::uint32_t cxx_abi;         ///< __GXX_ABI_VERSION (Itanium C++ ABI revision)
  std::uint32_t glibcxx_cxx11_abi;  ///< _GLIBCXX_USE_CXX11_ABI (std::string layout)
  std::uint32_t eigen_version;   ///< world*10000 + major*100 + minor
  std::uint32_t eigen_max_align_bytes;  ///< EIGEN_MAX_STATIC_ALIGN_BYTES: SIMD alignment
  std::uint32_t pointer_bits;
};

#if defined(__clang__)
#define KINELAB_COMPILER_ID "Clang"
#define KINELAB_COMPILER_MAJOR __clang_major__
#elif defined(__GNUC__)
#define KINELAB_COMPILER_ID "GNU"
#define KINELAB_COMPILER_MAJOR __GNUC__
#else
#error "kinelab supports GCC and Clang"
#endif

#ifndef _GLIBCXX_USE_CXX11_ABI
#define KINELAB_GLIBCXX_CXX11_ABI 0
#else
#define KINELAB_GLIBCXX_CXX11_ABI _GLIBCXX_USE_CXX11_ABI
#endif

/// The record of the translation unit that includes this header, i.e. of whoever is
/// compiling it (the host for its own view, a plugin for the record it exports).
constexpr AbiRecord current_abi_record() {
  return AbiRecord{kAbiMagic,
                   sizeof(AbiRecord),
                   kAbiRecordVersion,
                   KINELAB_SDK_VERSION_MAJOR,
                   KINELAB_SDK_VERSION_MINOR,
                   KINELAB_SDK_VERSION_PATCH,
                   KINELAB_COMPILER_ID,
                   KINELAB_COMPILER_MAJOR,
                   __GXX_ABI_VERSION,
                   KINELAB_GLIBCXX_CXX11_ABI,
                   EIGEN_WORLD_VERSION * 10000 + EIGEN_MAJOR_VERSION * 100 + EIGEN_MINOR_VERSION,
                   EIGEN_MAX_STATIC_ALIGN_BYTES,
                   static_cast<std::uint32_t>(sizeof(void*) * 8)};
}

/// Why a plugin's record is not loadable by a host with record `host`, or nothing when
/// it is. The reason is one line, e.g. "built for kinelab SDK 0.2, this host is SDK 0.3;
/// rebuild the plugin against this SDK".
///
/// The version rule: the majors must be equal. While the major is 0, every minor is
/// breaking: the minors must be equal too (a 0.2 plugin is refused by a 0.3 host and a 0.4
/// plugin as well). From 1.0 on, a plugin built for an older minor of the same major is
/// accepted (a 1.2 plugin loads into a 1.3 host), a newer minor is refused. The CMake package
/// version file (SameMinorVersion while the major is 0, then SameMajorVersion) and the
/// library's SOVERSION (major.minor while the major is 0, then the major) say the same.
KINELAB_SDK_EXPORT std::optional<std::string> abi_mismatch(const AbiRecord& plugin,
                                                           const AbiRecord& host);

/// One-line human description of a record, for `kinelab plugins` and error messages.
KINELAB_SDK_EXPORT std::string describe_abi(const AbiRecord& record);

}  // namespace kinelab
