#pragma once
/// \file
/// The log line by which the bench plugins report where a Points3D lives, so the benchmark
/// can prove (from the host's own log sink) that every stage saw the same object:
/// "points3d-<event> object=0x... data=0x...".

#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include <kinelab/data/points3d.hpp>

namespace kinelab::bench {

/// Addresses of a Points3D object and of its coordinate storage.
struct Points3dAddress {
  std::uintptr_t object = 0;  ///< address of the Points3D
  std::uintptr_t data = 0;    ///< address of xyz_m's first coefficient
  bool operator==(const Points3dAddress&) const = default;
};

/// The addresses of `p`.
inline Points3dAddress address_of(const Points3D& p) {
  return {reinterpret_cast<std::uintptr_t>(&p), reinterpret_cast<std::uintptr_t>(p.xyz_m.data())};
}

/// "points3d-<event> object=0x... data=0x..." for `p`; `event` is "produced" (by the input
/// stage), "received" or "handed" (on, by a pass-through stage).
inline std::string address_message(std::string_view event, const Points3D& p) {
  const auto a = address_of(p);
  std::ostringstream s;
  s << "points3d-" << event << " object=0x" << std::hex << a.object << " data=0x" << a.data;
  return s.str();
}

/// Parses a message made by address_message with this `event`; nothing for any other text.
inline std::optional<Points3dAddress> parse_address_message(std::string_view text, std::string_view event) {
  const std::string head = "points3d-" + std::string(event) + " object=0x";
  const auto at = text.find(head);
  if (at == std::string_view::npos) return std::nullopt;
  std::istringstream s{std::string(text.substr(at + head.size()))};
  Points3dAddress a;
  std::string data_label;
  s >> std::hex >> a.object;
  s.ignore(1);  // the space
  if (!std::getline(s, data_label, 'x') || data_label != "data=0") return std::nullopt;
  s >> std::hex >> a.data;
  if (s.fail()) return std::nullopt;
  return a;
}

}  // namespace kinelab::bench
