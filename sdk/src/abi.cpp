#include "kinelab/abi.hpp"

#include <cstring>
#include <sstream>

namespace kinelab {
namespace {

std::string eigen_text(std::uint32_t v) {
  std::ostringstream s;
  s << v / 10000 << '.' << (v / 100) % 100 << '.' << v % 100;
  return s.str();
}

std::string compiler_text(const AbiRecord& r) {
  return std::string(r.compiler_id, strnlen(r.compiler_id, sizeof r.compiler_id)) + " " +
         std::to_string(r.compiler_major);
}

}  // namespace

std::optional<std::string> abi_mismatch(const AbiRecord& plugin, const AbiRecord& host) {
  if (plugin.magic != kAbiMagic) return "its kinelab_abi record has a wrong magic number (not a kinelab plugin?)";
  if (plugin.record_version != host.record_version || plugin.record_size < sizeof(AbiRecord))
    return "ABI record version " + std::to_string(plugin.record_version) + " (" +
           std::to_string(plugin.record_size) + " bytes), this host reads version " +
           std::to_string(host.record_version);
  if (plugin.sdk_major != host.sdk_major)
    return "built for kinelab SDK " + std::to_string(plugin.sdk_major) + ".x, this host is SDK " +
           std::to_string(host.sdk_major) + ".x; rebuild the plugin against this SDK";
  // While the major is 0 every minor is breaking (0.x makes no promise between minors);
  // from 1.0 on a plugin of an older minor of the same major keeps working in a newer host.
  const bool minor_ok = host.sdk_major == 0 ? plugin.sdk_minor == host.sdk_minor : plugin.sdk_minor <= host.sdk_minor;
  if (!minor_ok)
    return "built for kinelab SDK " + std::to_string(plugin.sdk_major) + "." + std::to_string(plugin.sdk_minor) +
           ", this host is SDK " + std::to_string(host.sdk_major) + "." + std::to_string(host.sdk_minor) +
           "; rebuild the plugin against this SDK";
  if (compiler_text(plugin) != compiler_text(host))
    return "built with " + compiler_text(plugin) + ", this host with " + compiler_text(host) +
           "; rebuild the plugin with the host's compiler";
  if (plugin.cxx_abi != host.cxx_abi || plugin.glibcxx_cxx11_abi != host.glibcxx_cxx11_abi)
    return "C++ ABI " + std::to_string(plugin.cxx_abi) + "/cxx11=" +
           std::to_string(plugin.glibcxx_cxx11_abi) + ", this host uses " + std::to_string(host.cxx_abi) +
           "/cxx11=" + std::to_string(host.glibcxx_cxx11_abi);
  if (plugin.eigen_version != host.eigen_version)
    return "built with Eigen " + eigen_text(plugin.eigen_version) + ", this host with Eigen " +
           eigen_text(host.eigen_version);
  if (plugin.eigen_max_align_bytes != host.eigen_max_align_bytes)
    return "Eigen alignment " + std::to_string(plugin.eigen_max_align_bytes) +
           " bytes, this host uses " + std::to_string(host.eigen_max_align_bytes) +
           " (different SIMD flags: build plugin and host with the same -march)";
  if (plugin.pointer_bits != host.pointer_bits)
    return std::to_string(plugin.pointer_bits) + "-bit library, this host is " +
           std::to_string(host.pointer_bits) + "-bit";
  return std::nullopt;
}

std::string describe_abi(const AbiRecord& r) {
  return "SDK " + std::to_string(r.sdk_major) + "." + std::to_string(r.sdk_minor) + "." +
         std::to_string(r.sdk_patch) + ", " + compiler_text(r) + ", Eigen " +
         eigen_text(r.eigen_version) + ", align " + std::to_string(r.eigen_max_align_bytes);
}

}  // namespace kinelab
