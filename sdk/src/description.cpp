#include "kinelab/description.hpp"

#include <algorithm>

#include "kinelab/error.hpp"
#include "kinelab/suggest.hpp"

namespace kinelab {

DataDescription DataDescription::unknown(DataKind kind) {
  DataDescription d;
  d.kind = kind;
  return d;
}

DataDescription DataDescription::points2d(std::string camera, std::optional<Names> landmarks) {
  DataDescription d = unknown(DataKind::points2d);
  d.cameras = Names{std::move(camera)};
  d.landmarks = std::move(landmarks);
  return d;
}

DataDescription DataDescription::points3d(std::optional<Names> landmarks) {
  DataDescription d = unknown(DataKind::points3d);
  d.landmarks = std::move(landmarks);
  return d;
}

DataDescription DataDescription::camera_set(Names cameras) {
  DataDescription d = unknown(DataKind::camera_set);
  d.cameras = std::move(cameras);
  return d;
}

DataDescription DataDescription::series_set(std::vector<SeriesInfo> series) {
  DataDescription d = unknown(DataKind::series);
  d.series = std::move(series);
  return d;
}

// impl_ is null until something is added (and in a moved-from object): empty.
struct InputDescriptions::Impl {
  std::vector<std::pair<std::string, std::vector<DataDescription>>> ports;
};
InputDescriptions::InputDescriptions() = default;
InputDescriptions::InputDescriptions(const InputDescriptions& other)
    : impl_(other.impl_ ? std::make_unique<Impl>(*other.impl_) : nullptr) {}
InputDescriptions::InputDescriptions(InputDescriptions&& other) noexcept = default;
InputDescriptions& InputDescriptions::operator=(const InputDescriptions& other) {
  if (this != &other) *this = InputDescriptions(other);
  return *this;
}
InputDescriptions& InputDescriptions::operator=(InputDescriptions&& other) noexcept = default;
InputDescriptions::~InputDescriptions() = default;

struct OutputDescriptions::Impl {
  std::vector<std::pair<std::string, DataDescription>> items;
};
OutputDescriptions::OutputDescriptions() = default;
OutputDescriptions::OutputDescriptions(const OutputDescriptions& other)
    : impl_(other.impl_ ? std::make_unique<Impl>(*other.impl_) : nullptr) {}
OutputDescriptions::OutputDescriptions(OutputDescriptions&& other) noexcept = default;
OutputDescriptions& OutputDescriptions::operator=(const OutputDescriptions& other) {
  if (this != &other) *this = OutputDescriptions(other);
  return *this;
}
OutputDescriptions& OutputDescriptions::operator=(OutputDescriptions&& other) noexcept = default;
OutputDescriptions::~OutputDescriptions() = default;
const std::vector<std::pair<std::string, DataDescription>>& OutputDescriptions::items() const {
  static const std::vector<std::pair<std::string, DataDescription>> none;
  return impl_ ? impl_->items : none;
}

const std::vector<DataDescription>& InputDescriptions::port(std::string_view name) const {
  static const std::vector<DataDescription> empty;
  if (!impl_) return empty;
  for (const auto& [n, v] : impl_->ports)
    if (n == name) return v;
  return empty;
}

std::optional<std::vector<std::string>> InputDescriptions::cameras(std::string_view name) const {
  const auto& values = port(name);
  if (values.empty()) return std::nullopt;
  std::vector<std::string> out;
  for (const auto& d : values) {
    if (!d.cameras) return std::nullopt;
    for (const auto& c : *d.cameras)
      if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  }
  return out;
}

std::optional<std::vector<std::string>> InputDescriptions::landmarks(std::string_view name) const {
  const auto& values = port(name);
  if (values.empty()) return std::nullopt;
  for (const auto& d : values)
    if (!d.landmarks) return std::nullopt;
  std::vector<std::string> out;
  for (const auto& l : *values.front().landmarks)
    if (std::all_of(values.begin(), values.end(), [&](const DataDescription& d) {
          return std::find(d.landmarks->begin(), d.landmarks->end(), l) != d.landmarks->end();
        }))
      out.push_back(l);
  return out;
}

std::optional<std::vector<std::string>> InputDescriptions::series_names(std::string_view name) const {
  const auto& values = port(name);
  if (values.empty()) return std::nullopt;
  std::vector<std::string> out;
  for (const auto& d : values) {
    if (!d.series) return std::nullopt;
    for (const auto& s : *d.series)
      if (std::find(out.begin(), out.end(), s.name) == out.end()) out.push_back(s.name);
  }
  return out;
}

void InputDescriptions::add(const std::string& port, DataDescription description) {
  if (!impl_) impl_ = std::make_unique<Impl>();
  for (auto& [n, v] : impl_->ports)
    if (n == port) {
      v.push_back(std::move(description));
      return;
    }
  impl_->ports.emplace_back(port, std::vector<DataDescription>{std::move(description)});
}

void OutputDescriptions::add(const std::string& port, DataDescription description) {
  if (!impl_) impl_ = std::make_unique<Impl>();
  impl_->items.emplace_back(port, std::move(description));
}

OutputDescriptions OutputDescriptions::same_as(const InputDescriptions& inputs, const std::vector<std::string>& ports) {
  OutputDescriptions out;
  for (const auto& port : ports)
    for (const auto& d : inputs.port(port)) out.add(port, d);
  return out;
}

void require_known_name(std::string_view what, const std::string& name,
                        const std::optional<std::vector<std::string>>& known, const std::string& param,
                        const std::string& key) {
  if (!known || std::find(known->begin(), known->end(), name) != known->end()) return;
  std::string list;
  for (const auto& k : *known) list += (list.empty() ? "" : ", ") + k;
  const std::string w(what);
  const std::string ws = w.ends_with('s') ? w : w + "s";  // "cameras", but "series"
  throw ParamError(param, key,
                   "unknown " + w + " '" + name + "'" + did_you_mean(name, *known) +
                       (known->empty() ? "; the inputs have no " + ws : "; the inputs have " + ws + ": " + list));
}

void require_known_keys(std::string_view what, const std::vector<std::string>& keys,
                        const std::optional<std::vector<std::string>>& known, const std::string& param, bool every) {
  if (!known) return;
  for (const auto& k : keys) require_known_name(what, k, known, param, k);
  if (!every) return;
  std::string list;
  for (const auto& k : *known) list += (list.empty() ? "" : ", ") + k;
  for (const auto& k : *known)
    if (std::find(keys.begin(), keys.end(), k) == keys.end())
      throw ParamError(param, "no entry for " + std::string(what) + " '" + k + "' in " + param + "; the inputs have " +
                                  std::string(what) + "s: " + list);
}

}  // namespace kinelab
