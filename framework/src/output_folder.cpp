#include "kinelab/host/output_folder.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <fstream>
#include <future>
#include <optional>
#include <ostream>
#include <regex>
#include <set>
#include <thread>

#include <kinelab/error.hpp>

#include "kinelab/host/durable_file.hpp"
#include "kinelab/host/hashing_file_buf.hpp"
#include "kinelab/host/pending_temp_files.hpp"
#include "kinelab/host/sha256.hpp"

namespace kinelab::host {
namespace {

// Temporary names: ".<final name>.tmp-<pid>-<n>", hidden and never a final name.
std::filesystem::path temp_beside(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  return target.parent_path() /
         ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
}

// The process that wrote a temporary file of temp_beside's form, or 0 for another name.
long temp_owner(const std::string& file_name) {
  static const std::regex temp_re(R"(\..+\.tmp-([0-9]{1,9})-[0-9]+)");
  std::smatch m;
  if (!std::regex_match(file_name, m, temp_re)) return 0;
  return std::stol(m[1].str());
}

// A temporary file is stale when the process that wrote it is gone (a run that ended
// abruptly: a second Ctrl-C, SIGKILL, a crash). A live writer's files are left alone.
bool owner_is_gone(long pid) {
  return pid > 0 && pid != ::getpid() && ::kill(static_cast<pid_t>(pid), 0) == -1 && errno == ESRCH;
}

// Renames the finished (already flushed) `temp` to `target`. The caller flushes the folder
// (at once, or once for many renames: OutputFolder::sync_folders) so the new name is on disk.
void rename_into_place(const std::filesystem::path& temp, const std::filesystem::path& target) {
  std::error_code ec;
  std::filesystem::rename(temp, target, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    throw Error("cannot move the finished file into place at " + target.string() + ": " + ec.message());
  }
}

}  // namespace

namespace {

// Writes `text` to `temp` and, with `flush`, fsyncs it; removes it on any failure.
void write_temp_text(const std::filesystem::path& temp, const std::filesystem::path& file, const std::string& text,
                     bool flush) {
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(temp, ec);
      throw Error("cannot write " + file.string());
    }
  }
  if (!flush) return;
  try {
    sync_file(temp);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(temp, ec);
    throw;
  }
}

}  // namespace

void replace_file(const std::filesystem::path& file, const std::string& text) {
  const auto temp = temp_beside(file);
  const PendingTempFile pending(temp);
  write_temp_text(temp, file, text, false);
  rename_into_place(temp, file);
}

void write_file_atomically(const std::filesystem::path& file, const std::string& text,
                           const std::function<void()>& before_rename) {
  const auto temp = temp_beside(file);
  const PendingTempFile pending(temp);
  if (!before_rename) {
    write_temp_text(temp, file, text, true);
  } else {
    // Two flushes that do not depend on each other, at once (a disk cache flush each).
    write_temp_text(temp, file, text, false);
    auto other = std::async(std::launch::async, before_rename);
    std::exception_ptr failure;
    try {
      sync_file(temp);
    } catch (...) {
      failure = std::current_exception();
    }
    try {
      other.get();
    } catch (...) {
      if (!failure) failure = std::current_exception();
    }
    if (failure) {
      std::error_code ec;
      std::filesystem::remove(temp, ec);
      std::rethrow_exception(failure);
    }
  }
  rename_into_place(temp, file);
  sync_folder(file.parent_path());
}

OutputFolder::OutputFolder(std::filesystem::path dir, std::vector<std::filesystem::path> inputs) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw Error("cannot create the output folder " + dir.string() + (ec ? ": " + ec.message() : ""));
  dir_ = std::filesystem::canonical(dir);
  for (auto& i : inputs) inputs_.push_back(std::filesystem::weakly_canonical(i, ec));
  sweep_stale_temp_files();
}

void OutputFolder::sweep_stale_temp_files() {
  std::error_code ec;
  std::vector<std::filesystem::path> stale;
  for (auto it = std::filesystem::recursive_directory_iterator(dir_, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    if (owner_is_gone(temp_owner(it->path().filename().string()))) stale.push_back(it->path());
  }
  for (const auto& file : stale)
    if (std::filesystem::remove(file, ec)) stale_removed_.push_back(std::filesystem::relative(file, dir_, ec));
}

std::filesystem::path OutputFolder::folder_inside(const std::filesystem::path& rel, std::error_code& ec) const {
  // dir_ is canonical, so only the parts of the name below it can be links: look at those
  // (none for a file at the top) instead of resolving the whole path from the root, which
  // costs a readlink per component for every file a run writes. The first part that does
  // not exist ends the walk: what follows it will be made as real folders.
  auto folder = dir_;
  for (const auto& part : rel.parent_path()) {
    if (part == "." || part.empty()) continue;
    const auto next = folder / part;
    const auto status = std::filesystem::symlink_status(next, ec);
    if (std::filesystem::is_symlink(status)) return std::filesystem::weakly_canonical((dir_ / rel).parent_path(), ec);
    ec.clear();
    folder = next;
    if (!std::filesystem::exists(status)) break;
  }
  return (dir_ / rel).parent_path().lexically_normal();
}

std::filesystem::path OutputFolder::target_for(const std::string& relative_name) const {
  const std::filesystem::path rel(relative_name);
  if (relative_name.empty() || rel.is_absolute())
    throw Error("artifact name '" + relative_name + "' must be a relative file name inside the output folder");
  for (const auto& part : rel)
    if (part == "..") throw Error("artifact name '" + relative_name + "' must not leave the output folder ('..')");
  // The folder that will hold the file, its symbolic links resolved, must be inside the
  // output folder: a link planted there (out/sub -> /elsewhere) must not carry a write out.
  std::error_code ec;
  const auto folder = folder_inside(rel, ec);
  const auto inside = folder.lexically_relative(dir_);
  if (ec || inside.empty() || *inside.begin() == "..")
    throw Error("refusing to write '" + relative_name + "': " + (dir_ / rel).parent_path().string() +
                " leads out of the output folder " + dir_.string() + " (a symbolic link?); remove the link");
  const auto target = folder / rel.filename();
  // A symbolic link under the final name: the rename would replace the link, but an input
  // it points at is refused by name, and a link is never silently written through.
  const auto status = std::filesystem::symlink_status(target, ec);
  if (std::filesystem::is_symlink(status)) {
    const auto points_to = std::filesystem::weakly_canonical(target, ec);
    throw Error("refusing to write " + target.string() + ": it is a symbolic link (to " + points_to.string() +
                "); kinelab writes only real files inside the output folder; remove the link");
  }
  for (const auto& input : inputs_)
    if (target == input)
      throw Error("refusing to write " + target.string() + ": it is an input of this run; choose another --out folder");
  return target;
}

std::filesystem::path OutputFolder::write(const std::string& relative_name, const std::string& stage,
                                          const std::string& description,
                                          const std::function<void(std::ostream&)>& writer) {
  // The bytes are hashed as they are written (HashingFileBuf), not read back afterwards.
  std::optional<std::string> sha256;
  Finished f = write_temp(relative_name, [&](const std::filesystem::path& temp, bool flush) {
    HashingFileBuf file(temp);
    if (!file.is_open()) throw Error("cannot create " + temp.string());
    std::ostream out(&file);
    writer(out);
    out.flush();
    if (!out || !file.close(flush)) throw Error("writing " + temp.string() + " failed (disk full?)");
    sha256 = file.sha256();
  });
  f.stage = stage;
  f.description = description;
  f.sha256 = std::move(sha256);
  return commit(std::move(f));
}

std::filesystem::path OutputFolder::write_file(const std::string& relative_name, const std::string& stage,
                                               const std::string& description,
                                               const std::function<void(const std::filesystem::path&)>& writer) {
  // The writer filled the file by its path: flush it to disk before it is renamed.
  Finished f = write_temp(relative_name, [&](const std::filesystem::path& temp, bool flush) {
    writer(temp);
    if (flush && std::filesystem::is_regular_file(temp)) sync_file(temp);
  });
  f.stage = stage;
  f.description = description;
  return commit(std::move(f));
}

bool OutputFolder::grouping() const {
  std::lock_guard lock(mutex_);
  return grouping_;
}

OutputFolder::Finished OutputFolder::write_temp(
    const std::string& relative_name, const std::function<void(const std::filesystem::path&, bool flush)>& writer) {
  Finished f;
  f.target = target_for(relative_name);
  std::error_code ec;
  std::filesystem::create_directories(f.target.parent_path(), ec);
  f.temp = temp_beside(f.target);
  f.guard = std::make_unique<PendingTempFile>(f.temp);
  try {
    writer(f.temp, !grouping());
  } catch (...) {
    std::filesystem::remove(f.temp, ec);
    throw;
  }
  if (!std::filesystem::is_regular_file(f.temp)) throw Error("the writer of " + relative_name + " wrote no file");
  return f;
}

void OutputFolder::flush_before_renames(std::shared_future<void> flushed) {
  std::lock_guard lock(mutex_);
  before_renames_ = std::move(flushed);
}

void OutputFolder::wait_before_renaming() const {
  std::shared_future<void> gate;
  {
    std::lock_guard lock(mutex_);
    gate = before_renames_;
  }
  if (gate.valid()) gate.get();  // rethrows its failure, every time
}

std::filesystem::path OutputFolder::commit(Finished f) {
  const auto target = f.target;
  {
    std::lock_guard lock(mutex_);
    if (grouping_) {
      group_.push_back(std::move(f));
      return target;
    }
  }
  const std::string sha256 = f.sha256 ? *f.sha256 : sha256_file(f.temp);
  try {
    wait_before_renaming();
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(f.temp, ec);
    throw;
  }
  rename_into_place(f.temp, target);
  {
    std::lock_guard lock(mutex_);
    unsynced_folders_.insert(target.parent_path());
  }
  return record(target, f.stage, f.description, sha256);
}

void OutputFolder::begin_group() {
  std::lock_guard lock(mutex_);
  grouping_ = true;
}

void OutputFolder::end_group() {
  std::vector<Finished> files;
  {
    std::lock_guard lock(mutex_);
    files.swap(group_);
    grouping_ = false;
  }
  // Concurrent fsyncs are served by shared cache flushes of the disk; a few threads are
  // enough for that (a stage may write hundreds of small files).
  std::vector<std::string> errors(files.size());
  std::atomic<std::size_t> next{0};
  auto flush_some = [&] {
    for (std::size_t i = next++; i < files.size(); i = next++) {
      try {
        sync_file(files[i].temp);
      } catch (const std::exception& e) {
        errors[i] = e.what();
      }
    }
  };
  {
    std::vector<std::jthread> helpers;
    for (std::size_t t = 1; t < std::min<std::size_t>(files.size(), 8); ++t) helpers.emplace_back(flush_some);
    flush_some();
  }
  std::string first_error;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const auto temp = files[i].temp;
    try {
      if (!errors[i].empty()) throw Error(errors[i]);
      commit(std::move(files[i]));  // its temporary file stays registered until renamed
    } catch (const std::exception& e) {
      std::error_code ec;
      std::filesystem::remove(temp, ec);
      if (first_error.empty()) first_error = e.what();
    }
  }
  if (!first_error.empty()) throw Error(first_error);
}

void OutputFolder::sync_folders() {
  wait_before_renaming();
  std::set<std::filesystem::path> folders;
  {
    std::lock_guard lock(mutex_);
    folders.swap(unsynced_folders_);
  }
  for (auto it = folders.begin(); it != folders.end(); ++it) {
    try {
      sync_folder(*it);
    } catch (...) {
      std::lock_guard lock(mutex_);
      unsynced_folders_.insert(it, folders.end());  // still not known to be on disk
      throw;
    }
  }
}

OutputFolder::~OutputFolder() {
  // Best effort for a folder whose owner never called end_group or sync_folders (a run
  // that threw): the finished files of an open group are committed as outside a group.
  try {
    end_group();
  } catch (...) {
  }
  try {
    sync_folders();
  } catch (...) {
  }
}

std::filesystem::path OutputFolder::record(const std::filesystem::path& target, const std::string& stage,
                                           const std::string& description, std::string sha256) {
  std::error_code ec;
  // target comes from target_for: a lexically normal path inside the canonical dir_.
  ArtifactRecord rec{target.lexically_relative(dir_), stage, description,
                     std::filesystem::file_size(target, ec), std::move(sha256)};
  std::lock_guard lock(mutex_);
  // Writing the same name twice replaces the earlier record.
  for (auto& a : artifacts_)
    if (a.path == rec.path) {
      a = rec;
      return target;
    }
  artifacts_.push_back(std::move(rec));
  return target;
}

std::vector<ArtifactRecord> OutputFolder::artifacts() const {
  std::lock_guard lock(mutex_);
  return artifacts_;
}

}  // namespace kinelab::host
