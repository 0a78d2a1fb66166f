#include "kinelab/host/run_fingerprint.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <system_error>

#include "kinelab/host/run_record.hpp"
#include "kinelab/host/sha256.hpp"

namespace kinelab::host {

std::string FileHashCache::sha256(const std::filesystem::path& file) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(file, ec);
  if (ec) return "missing";
  const auto mtime = std::filesystem::last_write_time(file, ec);
  if (ec) return "missing";
  auto it = entries_.find(file);
  if (it != entries_.end() && it->second.bytes == bytes && it->second.mtime == mtime) return it->second.sha256;
  std::string hash;
  try {
    hash = sha256_file(file);
  } catch (const std::exception&) {
    return "missing";
  }
  entries_[file] = {bytes, mtime, hash};
  return hash;
}

RunFingerprint run_fingerprint(const ValidatedPipeline& pipeline, FileHashCache& hashes) {
  RunFingerprint fp;
  std::string& t = fp.text;
  t += "kinelab " + std::string(host_version()) + "\n";
  t += "config " + sha256_hex(pipeline.config.text) + "\n";
  for (const auto& [name, value] : pipeline.config.variables) t += "variable " + name + "=" + value + "\n";
  for (const auto& vs : pipeline.stages) {
    // The scan hashed the library to check its manifest: the same bytes, not read twice.
    const std::string lib = vs.plugin->sha256.empty() ? hashes.sha256(vs.plugin->file) : vs.plugin->sha256;
    fp.library_sha256[vs.config->id] = lib;
    t += "stage " + vs.config->id + " " + vs.plugin->info().name + " " + vs.plugin->info().version + " " + lib + "\n";
    for (const auto& [name, v] : vs.params.all()) t += "  " + name + "=" + v.to_text() + "\n";
  }
  std::vector<std::filesystem::path> inputs = pipeline.input_files;
  std::sort(inputs.begin(), inputs.end());
  inputs.erase(std::unique(inputs.begin(), inputs.end()), inputs.end());
  for (const auto& f : inputs) {
    fp.inputs.emplace_back(f.string(), hashes.sha256(f));
    t += "input " + f.string() + " " + fp.inputs.back().second + "\n";
  }
  fp.sha256 = sha256_hex(t);
  return fp;
}

namespace {

/// Sets the scheduling policy of `thread` (priority 0: the only one SCHED_IDLE and
/// SCHED_OTHER have). A refusal only costs wall time: the hash is the same.
void set_policy(std::thread& thread, int policy) {
  sched_param zero{};
  ::pthread_setschedparam(thread.native_handle(), policy, &zero);
}

}  // namespace

BackgroundFingerprint::BackgroundFingerprint(const ValidatedPipeline& pipeline, FileHashCache& hashes)
    : result_(promise_.get_future()) {
  thread_ = std::thread([this, &pipeline, &hashes] {
    try {
      promise_.set_value(run_fingerprint(pipeline, hashes));
    } catch (...) {
      promise_.set_exception(std::current_exception());
    }
  });
  // Set from here, not by the thread itself: get() below may come before the thread runs.
  set_policy(thread_, SCHED_IDLE);
}

BackgroundFingerprint::~BackgroundFingerprint() { finish(); }

void BackgroundFingerprint::finish() {
  if (!thread_.joinable()) return;
  set_policy(thread_, SCHED_OTHER);  // waited for now: not starved by a busy machine
  thread_.join();
}

RunFingerprint BackgroundFingerprint::get() {
  finish();
  return result_.get();
}

}  // namespace kinelab::host
