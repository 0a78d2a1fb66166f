#include "kinelab/host/pending_temp_files.hpp"

#include <unistd.h>

#include <array>
#include <atomic>
#include <cstring>

namespace kinelab::host {
namespace {

// A slot is free (0), being filled (1) or holding a path (2). The signal handler reads only
// slots in state 2, whose path is complete and NUL-terminated.
constexpr int kSlots = 64;
constexpr std::size_t kPathBytes = 4096;
struct Slot {
  std::atomic<int> state{0};
  char path[kPathBytes];
};
std::array<Slot, kSlots> slots;
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

}  // namespace

PendingTempFile::PendingTempFile(const std::filesystem::path& temp) {
  const std::string& text = temp.native();
  if (text.size() >= kPathBytes) return;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (!slots[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(slots[i].path, text.c_str(), text.size() + 1);
    slots[i].state.store(2);
    slot_ = i;
    return;
  }
}

PendingTempFile::~PendingTempFile() {
  if (slot_ >= 0) slots[slot_].state.store(0);
}

void unlink_pending_temp_files() noexcept {
  for (auto& s : slots)
    if (s.state.load() == 2) ::unlink(s.path);  // ENOENT when it was renamed meanwhile: fine
}

}  // namespace kinelab::host
