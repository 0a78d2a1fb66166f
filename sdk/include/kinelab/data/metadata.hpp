#pragma once
/// \file
/// Per-value metadata: a small ordered map of text keys to text values that every data
/// value carries as its member `meta` (subject, units, source file, ...).

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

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
class Metadata {
 public:
  using Entry = std::pair<std::string, std::string>;

  /// Sets `key` to `value` (replacing an earlier value in place, else appending).
  void set(std::string_view key, std::string value) {
    for (auto& [k, v] : entries_)
      if (k == key) {
        v = std::move(value);
        return;
      }
    entries_.emplace_back(std::string(key), std::move(value));
  }
  /// True when `key` is set.
  bool has(std::string_view key) const { return find(key) != nullptr; }
  /// The value of `key`, or `fallback` when it is not set.
  std::string get(std::string_view key, std::string_view fallback = {}) const {
    const std::string* v = find(key);
    return v ? *v : std::string(fallback);
  }
  /// The value of `key`, or nullptr.
  const std::string* find(std::string_view key) const {
    for (const auto& [k, v] : entries_)
      if (k == key) return &v;
    return nullptr;
  }
  /// Removes `key`; true when it was set.
  bool erase(std::string_view key) {
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
      if (it->first == key) {
        entries_.erase(it);
        return true;
      }
    return false;
  }
  /// Every entry, in order.
  const std::vector<Entry>& entries() const { return entries_; }
  std::size_t size() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }
  bool operator==(const Metadata&) const = default;

 private:
  std::vector<Entry> entries_;
};

}  // namespace kinelab
