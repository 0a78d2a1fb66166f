#pragma once
/// \file
/// Per-value metadata: a small ordered map of text keys to text values that every data
/// value carries as its member `meta` (subject, units, source file, ...).

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "kinelab/sdk_export.hpp"

namespace kinelab {

/// Keys the stock plugins use; a plugin may add its own ("lab.protocol", ...).
namespace meta_keys {
inline constexpr std::string_view source_file = "source_file";  ///< the file an input plugin read
inline constexpr std::string_view subject = "subject";          ///< who was measured
inline constexpr std::string_view trial = "trial";              ///< trial name or number
inline constexpr std::string_view units = "units";              ///< units of the source before conversion
}  // namespace meta_keys

/// Text key -> text value, in the order keys were first set. Small by design (a lookup is
/// a linear scan): a handful of entries per value, not data.
class KINELAB_SDK_EXPORT Metadata {
 public:
  using Entry = std::pair<std::string, std::string>;

  Metadata();
  Metadata(const Metadata& other);
  Metadata(Metadata&& other) noexcept;
  Metadata& operator=(const Metadata& other);
  Metadata& operator=(Metadata&& other) noexcept;
  ~Metadata();

  /// Sets `key` to `value` (replacing an earlier value in place, else appending).
  void set(std::string_view key, std::string value);
  /// True when `key` is set.
  bool has(std::string_view key) const { return find(key) != nullptr; }
  /// The value of `key`, or `fallback` when it is not set.
  std::string get(std::string_view key, std::string_view fallback = {}) const;
  /// The value of `key`, or nullptr.
  const std::string* find(std::string_view key) const;
  /// Removes `key`; true when it was set.
  bool erase(std::string_view key);
  /// Every entry, in order.
  const std::vector<Entry>& entries() const;
  std::size_t size() const { return entries().size(); }
  bool empty() const { return entries().empty(); }
  bool operator==(const Metadata& other) const { return entries() == other.entries(); }

 private:
  struct Impl;                  // the entries in order
  std::unique_ptr<Impl> impl_;  // pimpl; null while empty (most values carry little metadata)
};

}  // namespace kinelab
