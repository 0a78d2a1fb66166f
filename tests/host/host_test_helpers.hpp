#pragma once
// Helpers of the host tests: fixture plugin folders, running the CLI in a chosen folder,
// reading its output line by line, and reading run.json through an independent parser.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace kinelab::test::host {

/// <build>/tests/host/fixtures/<group> (good, wrong_abi, eigen_align, missing_factory,
/// throwing_ctor, no_record, invalid_decl, duplicate).
std::filesystem::path fixture_dir(const std::string& group);
/// The file of fixture library `name` in `group`: <group>/kinelab-host_fixture_<name>.so.
std::filesystem::path fixture_library(const std::string& group, const std::string& name);

/// The environment the tests run the CLI with: KINELAB_PLUGIN_PATH = the given folders
/// (empty: no extra folder), so the runner's own environment does not leak in.
std::vector<std::string> plugin_env(const std::vector<std::filesystem::path>& dirs);

/// A copy of the built CLI at <temp>/bin/kinelab (made once per test process, removed at
/// exit). Its bundle folder <temp>/lib/kinelab/plugins does not exist, so the tests see
/// exactly the plugins they name, whatever the state of the stock bundle.
const std::filesystem::path& isolated_cli();

/// Runs the isolated CLI with `args` and `env` entries added to the environment.
CommandResult cli(const std::vector<std::string>& args, const std::vector<std::string>& env);
/// Runs the isolated CLI with `args` in folder `cwd` (through `env -C`).
CommandResult kinelab_in(const std::filesystem::path& cwd, const std::vector<std::string>& args,
                         const std::vector<std::string>& env);

/// The lines of `text` (without their '\n').
std::vector<std::string> lines_of(const std::string& text);
/// True when `text` has a line exactly equal to `line`.
bool has_line(const std::string& text, const std::string& line);
/// The lines of `text` that are diagnostics (contain ": error: ").
std::vector<std::string> error_lines(const std::string& text);

/// A JSON file flattened by Python's json module into "path" -> value, e.g.
/// "stages.0.id" -> "src", "status" -> "ok"; numbers in Python's repr, true/false/null as
/// written in JSON; objects and arrays also get "path.#" -> number of members.
std::map<std::string, std::string> flatten_json_file(const std::filesystem::path& file);
/// Same for JSON text.
std::map<std::string, std::string> flatten_json_text(const std::string& json);

/// The hex SHA-256 of a file as `sha256sum` computes it (an implementation independent of the host's).
std::string sha256sum(const std::filesystem::path& file);

/// `path` as the host prints it (weakly canonical).
std::string canonical_text(const std::filesystem::path& path);

/// Every file under `dir`, relative to it, sorted.
std::vector<std::string> files_under(const std::filesystem::path& dir);

}  // namespace kinelab::test::host
