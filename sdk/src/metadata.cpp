#include "kinelab/data/metadata.hpp"

#include <utility>

namespace kinelab {

struct Metadata::Impl {
  std::vector<Entry> entries;
};

Metadata::Metadata() = default;
Metadata::Metadata(const Metadata& other) : impl_(other.impl_ ? std::make_unique<Impl>(*other.impl_) : nullptr) {}
Metadata::Metadata(Metadata&& other) noexcept = default;
Metadata& Metadata::operator=(const Metadata& other) {
  if (this != &other) *this = Metadata(other);
  return *this;
}
Metadata& Metadata::operator=(Metadata&& other) noexcept = default;
Metadata::~Metadata() = default;

void Metadata::set(std::string_view key, std::string value) {
  if (!impl_) impl_ = std::make_unique<Impl>();
  for (auto& [k, v] : impl_->entries)
    if (k == key) {
      v = std::move(value);
      return;
    }
  impl_->entries.emplace_back(std::string(key), std::move(value));
}

std::string Metadata::get(std::string_view key, std::string_view fallback) const {
  const std::string* v = find(key);
  return v ? *v : std::string(fallback);
}

const std::string* Metadata::find(std::string_view key) const {
  for (const auto& [k, v] : entries())
    if (k == key) return &v;
  return nullptr;
}

bool Metadata::erase(std::string_view key) {
  if (!impl_) return false;
  for (auto it = impl_->entries.begin(); it != impl_->entries.end(); ++it)
    if (it->first == key) {
      impl_->entries.erase(it);
      return true;
    }
  return false;
}

const std::vector<Metadata::Entry>& Metadata::entries() const {
  static const std::vector<Entry> none;
  return impl_ ? impl_->entries : none;
}

}  // namespace kinelab
