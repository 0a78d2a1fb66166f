#pragma once
// Helpers shared by the tests: run the CLI, temporary folders, the shared real data.
#include <filesystem>
#include <string>
#include <vector>

namespace kinelab::test {

/// What a command printed and how it ended.
struct CommandResult {
  int exit_code = -1;   ///< exit status (128+signal when killed by a signal)
  std::string out;      ///< standard output
  std::string err;      ///< standard error
};

/// Runs `args` (argv, no shell) with `env` entries ("NAME=value") added to the environment.
CommandResult run(const std::vector<std::string>& args, const std::vector<std::string>& env = {});
/// Runs the built CLI (build/bin/kinelab) with `args`.
CommandResult run_kinelab(const std::vector<std::string>& args, const std::vector<std::string>& env = {});

/// A fresh empty folder under the system temp dir, removed when the object goes.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  /// path() / name
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// Writes `text` to `file`, creating parent folders.
void write_file(const std::filesystem::path& file, const std::string& text);
/// Reads a whole file; throws when it cannot.
std::string read_file(const std::filesystem::path& file);

/// ../shared/data/<relative> (whether or not it exists).
std::filesystem::path shared_data_path(const std::string& relative);
/// True when the environment says CI=true.
bool in_ci();

/// The source tree root and the build tree root.
std::filesystem::path source_dir();
std::filesystem::path binary_dir();
/// /usr/bin/python3 (the Python that has numpy, scipy and cv2).
std::string python();

}  // namespace kinelab::test

/// Declares `var` = ../shared/data/<relative>. When it is missing the test FAILS under
/// CI=true and is skipped with a message otherwise. Use at the top of a TEST body:
///   KINELAB_REQUIRE_SHARED_DATA(cube, "dlt/cube");
#define KINELAB_REQUIRE_SHARED_DATA(var, relative)                                          \
  const std::filesystem::path var = ::kinelab::test::shared_data_path(relative);            \
  if (!std::filesystem::exists(var)) {                                                      \
    if (::kinelab::test::in_ci()) {                                                         \
      FAIL() << "required real data " << var << " is missing (CI=true)";                    \
    } else {                                                                                \
      GTEST_SKIP() << "real data " << var << " is missing (not under CI, skipped)";          \
    }                                                                                       \
  }
