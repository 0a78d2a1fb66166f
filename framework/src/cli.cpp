#include "kinelab/host/cli.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <future>
#include <initializer_list>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <spdlog/sinks/ostream_sink.h>
#include <sstream>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <kinelab/abi.hpp>
#include <kinelab/number_text.hpp>

#include "kinelab/host/batch_command.hpp"
#include "kinelab/host/config_error.hpp"
#include "kinelab/host/durable_file.hpp"
#include "kinelab/host/external_command.hpp"
#include "kinelab/host/output_folder.hpp"
#include "kinelab/host/pipeline_config.hpp"
#include "kinelab/host/pipeline_runner.hpp"
#include "kinelab/host/pipeline_validator.hpp"
#include "kinelab/host/plugin_describer.hpp"
#include "kinelab/host/plugin_registry.hpp"
#include "kinelab/host/run_record.hpp"
#include "kinelab/host/run_summary.hpp"
#include "kinelab/host/stop_signal.hpp"
#include "kinelab/host/suggest.hpp"
#include "kinelab/host/trial_process.hpp"
#include "kinelab/host/trial_worker.hpp"

namespace kinelab::host {
namespace {

constexpr const char* kMainHelp = R"(kinelab - three-dimensional analysis of human motion

Usage:
  kinelab run CONFIG [--out DIR] [--set STAGE.PARAM=VALUE]... [options]
  kinelab validate CONFIG [--set STAGE.PARAM=VALUE]... [options]
  kinelab batch CONFIG --trials TRIALS.csv --out DIR [options]
  kinelab plugins [--json] [--config CONFIG] [--plugin-path DIR]...
  kinelab describe PLUGIN [--markdown | --json]
  kinelab describe --all [--markdown | --json]
  kinelab digitize [FRAMES] [options]   (a tool of its own, see below)
  kinelab view [RUN_FOLDER | FILE] [options]   (a tool of its own, see below)
  kinelab --version
  kinelab COMMAND --help

A pipeline config (YAML) lists stages; each stage uses a plugin (input sources,
calibration, synchronisation, reconstruction, filters, metrics, renderers,
exporters) and takes the outputs of the stages named in its inputs.

Commands:
  run        check a config, then run it, writing artifacts and run.json
  validate   check a config completely without running anything
  batch      run a config over every trial of a table, in parallel, resumable
  plugins    list the plugins found and the libraries refused
  describe   show a plugin's inputs, outputs and parameters

Any other COMMAND runs the program kinelab-COMMAND beside kinelab, with the
arguments after COMMAND: the desktop tools, kinelab digitize (the digitizer,
kinelab-digitize; 'kinelab digitize --help') and kinelab view (the 3D viewer,
kinelab-view; 'kinelab view --help').

Plugins are found in the bundle next to the program (<bin>/../lib/kinelab/plugins),
in the folders of KINELAB_PLUGIN_PATH (colon-separated), in a config's
plugin_paths: (relative to the config file) and in --plugin-path folders.
Nothing is loaded from the current folder implicitly. A plugin is listed from the
manifest beside its library and its library is loaded only when a config uses it;
KINELAB_LOAD_ALL=1 loads every library found (and checks every manifest).

Exit status: 0 success, 1 a stage failed, 2 usage or config error,
130 interrupted (Ctrl-C or SIGTERM).
Documentation: docs/ (config schema, plugin reference, writing a plugin).
)";

constexpr const char* kRunHelp = R"(Usage: kinelab run CONFIG [options]

Checks CONFIG completely (as 'validate' does), then runs its stages in order.
Every file is written atomically (temporary file, then rename) into the output
folder, with run.json (versions, config hash, stages with timings, artifacts)
and run.log. A stage may not write over an input of the run. A stage's progress
shows as one updating line on a terminal, as a log line every few seconds otherwise.
Ctrl-C (or SIGTERM) asks the running stage to stop: no further stage runs, no
temporary file is left, run.json says "interrupted"; a second Ctrl-C ends at once.

Options:
  --out DIR                 output folder (default: out/<name>/ in the current folder)
  --set STAGE.PARAM=VALUE   override a parameter, e.g. --set filter.cutoff_hz=8
                            (VALUE is YAML: 8, true, [1, 2], text); repeatable
  --var NAME=VALUE          the value of ${trial.NAME} in the config; repeatable
  --threads N               threads a stage may use (default: all cores)
  --plugin-path DIR         also load plugins from DIR; repeatable
  --quiet                   only warnings and errors on the terminal
  --verbose                 debug messages too
  -h, --help                this help

Exit status: 0 success, 1 a stage failed, 2 usage or config error, 130 interrupted.
)";

constexpr const char* kValidateHelp = R"(Usage: kinelab validate CONFIG [options]

Checks CONFIG without running anything: YAML syntax, unknown keys (with a
"did you mean"), unknown plugins, parameter types and ranges, required
parameters, missing or mistyped inputs, duplicate stage ids, cycles, the body
model, and each plugin's own checks of its parameters. Every problem is printed
as FILE:LINE:COLUMN: error: MESSAGE.

Options:
  --set STAGE.PARAM=VALUE   override a parameter (as for run); repeatable
  --var NAME=VALUE          the value of ${trial.NAME} in the config; repeatable
  --plugin-path DIR         also load plugins from DIR; repeatable
  -h, --help                this help

Exit status: 0 valid, 2 not valid or usage error.
)";

constexpr const char* kPluginsHelp = R"(Usage: kinelab plugins [options]

Lists every plugin found (name, version, kind, summary, library) and every
library that was found but refused, with the reason (wrong ABI, missing
factory, throwing constructor, duplicate name, ...). Plugins are read from
their manifests without loading their libraries; a library whose manifest is
missing, unreadable or stale is loaded instead and gets a "manifest:" line.
With KINELAB_LOAD_ALL=1 every library is loaded and checked against its manifest.

Options:
  --json                    machine-readable output
  --config CONFIG           also search the config's plugin_paths
  --plugin-path DIR         also load plugins from DIR; repeatable
  -h, --help                this help
)";

constexpr const char* kDescribeHelp = R"(Usage: kinelab describe PLUGIN [--markdown | --json]
       kinelab describe --all [--markdown | --json]

Shows a plugin's declaration: what it does, its inputs and outputs (data kinds),
and every parameter with type, unit, range, default and meaning. The plugin
reference in docs/plugins.md is 'kinelab describe --all --markdown'.

Options:
  --all                     every plugin
  --markdown                Markdown output
  --json                    JSON output
  --plugin-path DIR         also load plugins from DIR; repeatable
  -h, --help                this help
)";

struct Args {
  std::string command;
  std::vector<std::string> positional;
  std::optional<std::string> out;
  std::vector<std::string> sets;
  std::vector<std::string> vars;  ///< --var NAME=VALUE
  std::vector<std::string> plugin_paths;
  std::optional<std::string> config;
  unsigned threads = 0;
  bool help = false, json = false, markdown = false, all = false, quiet = false, verbose = false;
  std::vector<std::string> options;  ///< every option given, as written (e.g. "--out"), in order
};

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

const std::vector<std::string> kCommands{"run", "validate", "batch", "plugins", "describe"};

Args parse_args(int argc, char** argv) {
  Args a;
  std::vector<std::string> v(argv + 1, argv + argc);
  std::size_t i = 0;
  auto need_value = [&](const std::string& opt) -> std::string {
    if (i + 1 >= v.size()) throw UsageError(opt + " needs a value");
    return v[++i];
  };
  for (; i < v.size(); ++i) {
    const std::string& s = v[i];
    if (s.size() > 1 && s[0] == '-') a.options.push_back(s);
    if (s == "-h" || s == "--help") a.help = true;
    else if (s == "--version") a.command = a.command.empty() ? "--version" : a.command;
    else if (s == "--out") a.out = need_value(s);
    else if (s == "--set") a.sets.push_back(need_value(s));
    else if (s == "--var") a.vars.push_back(need_value(s));
    else if (s == "--plugin-path") a.plugin_paths.push_back(need_value(s));
    else if (s == "--config") a.config = need_value(s);
    else if (s == "--threads") {
      const auto t = need_value(s);
      try {
        std::size_t used = 0;
        const long n = std::stol(t, &used);
        if (used != t.size() || n < 1 || n > 1024) throw std::invalid_argument(t);
        a.threads = static_cast<unsigned>(n);
      } catch (const std::exception&) {
        throw UsageError("--threads needs a whole number from 1 to 1024, got '" + t + "'");
      }
    } else if (s == "--json") a.json = true;
    else if (s == "--markdown") a.markdown = true;
    else if (s == "--all") a.all = true;
    else if (s == "--quiet") a.quiet = true;
    else if (s == "--verbose") a.verbose = true;
    else if (s.size() > 1 && s[0] == '-') {
      const std::vector<std::string> opts{"--help", "--version", "--out", "--set", "--var", "--plugin-path", "--config",
                                          "--threads", "--json", "--markdown", "--all", "--quiet", "--verbose"};
      throw UsageError("unknown option '" + s + "'" + did_you_mean(s, opts));
    } else if (a.command.empty()) a.command = s;
    else a.positional.push_back(s);
  }
  return a;
}

// The options each command takes; every other option is refused (so `validate --out x`
// does not silently ignore --out). -h/--help is taken by every command.
const std::vector<std::pair<std::string, std::vector<std::string>>> kCommandOptions{
    {"run", {"--out", "--set", "--var", "--threads", "--plugin-path", "--quiet", "--verbose"}},
    {"validate", {"--set", "--var", "--plugin-path"}},
    {"plugins", {"--json", "--config", "--plugin-path"}},
    {"describe", {"--all", "--markdown", "--json", "--plugin-path"}},
};

void refuse_foreign_options(const Args& a) {
  for (const auto& [command, taken] : kCommandOptions) {
    if (command != a.command) continue;
    for (const auto& opt : a.options) {
      if (opt == "-h" || opt == "--help") continue;
      if (std::find(taken.begin(), taken.end(), opt) == taken.end())
        throw UsageError("'" + a.command + "' does not take option '" + opt + "'" + did_you_mean(opt, taken) +
                         "; see 'kinelab " + a.command + " --help'");
    }
  }
}

/// The run's loggers: `log` writes to the terminal and to run.log, `file_log` to run.log only.
struct RunLoggers {
  std::shared_ptr<spdlog::logger> log;
  std::shared_ptr<spdlog::logger> file_log;
};

// The log goes to the terminal and, in full, to run.log. The run.log copy is kept in memory
// and grows with what is logged (a preallocated ring would cost tens of MB before the first
// stage runs); it is written when the run ends.
RunLoggers make_loggers(const Args& a, std::ostringstream& log_text) {
  auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
  console->set_level(a.quiet ? spdlog::level::warn : a.verbose ? spdlog::level::debug : spdlog::level::info);
  auto file_copy = std::make_shared<spdlog::sinks::ostream_sink_mt>(log_text);
  file_copy->set_level(spdlog::level::debug);
  RunLoggers l;
  l.log = std::make_shared<spdlog::logger>("kinelab", spdlog::sinks_init_list{console, file_copy});
  l.file_log = std::make_shared<spdlog::logger>("kinelab-file", file_copy);
  for (const auto& logger : {l.log, l.file_log}) {
    logger->set_level(spdlog::level::debug);
    logger->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  }
  return l;
}

// A folder the registry has scanned already (a trial worker's earlier trial) is not scanned
// again: its libraries are known, and loaded ones stay loaded. A fresh registry scans all.
void scan_all(PluginRegistry& registry, const Args& a, const std::vector<std::filesystem::path>& config_paths) {
  auto scan = [&](const SearchPath& sp) {
    for (const auto& done : registry.searched())
      if (done.dir == sp.dir && done.origin == sp.origin) return;
    registry.scan(sp);
  };
  for (const auto& sp : PluginRegistry::default_search_paths()) scan(sp);
  for (const auto& p : config_paths) scan({p, SearchOrigin::config});
  for (const auto& p : a.plugin_paths) scan({std::filesystem::absolute(p), SearchOrigin::command_line});
}

void print_diagnostics(const ConfigError& e) {
  for (const auto& d : e.diagnostics()) std::cerr << d.text() << "\n";
}

void warn_refused(const PluginRegistry& registry) {
  for (const auto& r : registry.refused()) std::cerr << "warning: " << r.text() << "\n";
}

// A manifest found to differ from its library when the config loaded it: validation used
// the library's declaration, the user should rebuild.
void warn_lying_manifests(const PluginRegistry& registry) {
  for (const auto* p : registry.plugins())
    if (p->manifest_differs) std::cerr << "warning: " << p->file.string() << ": " << p->manifest_note << "\n";
}

std::string require_config(const Args& a) {
  if (a.positional.empty()) throw UsageError("'" + a.command + "' needs a CONFIG file");
  if (a.positional.size() > 1) throw UsageError("'" + a.command + "' takes one CONFIG, got '" + a.positional[1] + "' too");
  return a.positional[0];
}

/// Loads, scans and validates; prints diagnostics and returns nullopt on config errors.
std::optional<ValidatedPipeline> load_and_validate(const Args& a, PluginRegistry& registry) {
  const auto file = require_config(a);
  try {
    std::vector<ParamOverride> overrides;
    for (const auto& s : a.sets) overrides.push_back(parse_override(s));
    ConfigVariables vars;
    for (const auto& v : a.vars) vars.values.push_back(parse_variable(v));
    PipelineConfig cfg = load_pipeline_config(file, overrides, vars);
    scan_all(registry, a, cfg.plugin_paths);
    warn_refused(registry);
    auto pipeline = validate_pipeline(std::move(cfg), registry);
    warn_lying_manifests(registry);
    return pipeline;
  } catch (const ConfigError& e) {
    warn_lying_manifests(registry);
    print_diagnostics(e);
    return std::nullopt;
  }
}

int cmd_validate(const Args& a) {
  PluginRegistry registry;
  auto p = load_and_validate(a, registry);
  if (!p) return kExitUsage;
  std::cout << p->config.file.string() << ": valid (" << p->stages.size() << " stages: ";
  for (std::size_t i = 0; i < p->stages.size(); ++i)
    std::cout << (i ? " -> " : "") << p->stages[i].config->id;
  std::cout << ")\n";
  // Where each stage's code comes from: the library and the folder setting that found it.
  for (const auto& st : p->stages)
    std::cout << "  " << st.config->id << ": " << st.plugin->info().name << " " << st.plugin->info().version << " from "
              << st.plugin->file.string() << " [" << to_string(st.plugin->origin) << "]\n";
  return kExitOk;
}

/// `kinelab run`, with the plugins of `registry` (fresh for the command, kept across the
/// trials of a batch worker). Everything else is made anew for each run: loggers and the
/// run.log text, the output folder, progress reporters, the fingerprint's hash cache.
int cmd_run(const Args& a, PluginRegistry& registry) {
  std::ostringstream log_text;
  const RunLoggers loggers = make_loggers(a, log_text);
  const auto& log = loggers.log;
  follow_batch_parent();  // a trial of `kinelab batch` ends with its batch
  auto pipeline = load_and_validate(a, registry);
  if (!pipeline) return kExitUsage;
  const std::filesystem::path out_dir = a.out ? std::filesystem::path(*a.out) : std::filesystem::path("out") / pipeline->config.name;
  std::unique_ptr<OutputFolder> out;
  try {
    out = std::make_unique<OutputFolder>(out_dir, pipeline->input_files);
    for (const auto& input : out->inputs())  // their links resolved
      if (input.parent_path() == out->dir() && input.filename() == "run.json")
        throw Error("refusing to use " + out->dir().string() + " as the output folder: its run.json is an input of this run");
  } catch (const std::exception& e) {
    std::cerr << "kinelab: error: " << e.what() << "\n";
    return kExitUsage;
  }
  const auto started = utc_now();
  // Before the first file of this run: the folder's run.json (a previous run's "ok") is
  // replaced by a record that says this run is in progress, so a run killed half-way never
  // leaves new files beside a record that says "ok".
  // The record replaces the old one at once (a rename), and is flushed to disk (the file,
  // then the folder: two disk flushes) on a thread while the first stages run; no file of
  // this run gets its name before that has ended (OutputFolder::flush_before_renames).
  try {
    const auto record = out->dir() / "run.json";
    replace_file(record, running_record_json(*pipeline, started, ::getpid()));
    out->flush_before_renames(std::async(std::launch::async, [record] {
                                sync_file(record);
                                sync_folder(record.parent_path());
                              }).share());
  } catch (const std::exception& e) {
    std::cerr << "kinelab: error: cannot mark " << out->dir().string() << " as in progress: " << e.what() << "\n";
    return kExitUsage;
  }
  for (const auto& stale : out->stale_temp_files_removed())
    log->info("removed {}, a temporary file an interrupted run left", stale.string());
  log->info("running {} ({} stages) into {}", pipeline->config.file.string(), pipeline->stages.size(), out->dir().string());
  install_stop_handlers();
  RunOptions options;
  options.threads = a.threads;
  // One updating progress line on a terminal; periodic log lines in a pipe or file.
  options.progress.terminal = ::isatty(STDERR_FILENO) && !a.quiet ? stderr : nullptr;
  options.progress.log = log;
  options.progress.file_log = loggers.file_log;
  RunSummary summary(pipeline->config.summary);
  if (!pipeline->config.summary.empty())
    options.on_stage_outputs = [&](const std::string& id, const Outputs& o) { summary.on_stage(id, o); };
  // Hashing the inputs (tens of MB in a large capture) beside the stages, at the lowest
  // priority: only on a core they leave idle (docs/benchmarks.md#fixed-cost).
  FileHashCache hashes;
  BackgroundFingerprint fingerprint_task(*pipeline, hashes);
  RunResult result = run_pipeline(*pipeline, *out, options, log);
  const RunFingerprint fingerprint = fingerprint_task.get();
  // The terminal gets the error once, below; run.log gets it here.
  if (!result.ok) loggers.file_log->error("{}", result.error);
  try {
    log->flush();
    out->begin_group();  // summary.json and run.log: flushed to disk together
    if (result.ok && !pipeline->config.summary.empty()) {
      const auto values = summary.compute();
      for (const auto& v : values)
        if (!v.error.empty()) log->warn("summary '{}' ({} of {}): no value: {}", v.name, v.reduce, v.from, v.error);
      out->write("summary.json", "", "the run's summary values (summary: in the config)",
                 [&](std::ostream& s) { s << RunSummary::to_json(values); });
    }
    log->flush();
    const std::string text = log_text.str();
    out->write("run.log", "", "the run's log", [&](std::ostream& s) { s << text; });
    out->end_group();
    // Every file run.json lists is named on disk (sync_folders) before run.json is renamed
    // into place; that flush and run.json's own are made at once.
    write_file_atomically(out->dir() / "run.json", run_record_json(*pipeline, result, *out, started, &fingerprint),
                          [&] { out->sync_folders(); });
  } catch (const std::exception& e) {
    std::cerr << "kinelab: error: cannot write run.json: " << e.what() << "\n";
    return kExitStageFailed;
  }
  if (result.interrupted) {
    std::cerr << "kinelab: " << result.error << "; partial results and run.json in " << out->dir().string() << "\n";
    return kExitInterrupted;
  }
  if (!result.ok) {
    std::cerr << "kinelab: error: " << result.error << "\n";
    return kExitStageFailed;
  }
  std::cout << "done in " << fixed_text(result.duration_s, 3) << " s; results in " << out->dir().string() << "\n";
  for (const auto& art : out->artifacts()) std::cout << "  " << art.path.string() << "\n";
  std::cout << "  run.json\n";
  return kExitOk;
}

int cmd_plugins(const Args& a) {
  if (!a.positional.empty()) throw UsageError("'plugins' takes no arguments (use --config CONFIG for a config's plugin_paths)");
  PluginRegistry registry;
  std::vector<std::filesystem::path> config_paths;
  if (a.config) {
    try {
      config_paths = load_pipeline_config(*a.config).plugin_paths;
    } catch (const ConfigError& e) {
      print_diagnostics(e);
      return kExitUsage;
    }
  }
  scan_all(registry, a, config_paths);
  if (a.json) {
    std::cout << plugins_json(registry);
    return kExitOk;
  }
  for (const auto* p : registry.plugins()) {
    std::cout << p->info().name << " " << p->info().version << "  [" << to_string(p->info().kind) << "]  "
              << p->info().summary << "\n    " << p->file.string() << "\n";
    if (!p->manifest_note.empty()) std::cout << "    manifest: " << p->manifest_note << "\n";
  }
  if (registry.plugins().empty()) std::cout << "no plugins found\n";
  if (!registry.refused().empty()) {
    std::cout << "\nrefused:\n";
    for (const auto& r : registry.refused()) std::cout << "  " << r.text() << "\n";
  }
  std::cout << "\nsearched:\n";
  for (const auto& s : registry.searched()) std::cout << "  " << s.dir.string() << "  [" << to_string(s.origin) << "]\n";
  return kExitOk;
}

int cmd_describe(const Args& a) {
  PluginRegistry registry;
  scan_all(registry, a, {});
  if (a.markdown && a.json) throw UsageError("choose one of --markdown and --json");
  if (a.all) {
    if (!a.positional.empty()) throw UsageError("--all takes no plugin name");
    if (a.markdown) {
      std::cout << reference_markdown(registry.plugins());
    } else {
      for (const auto* p : registry.plugins()) std::cout << (a.json ? describe_json(*p) : describe_text(*p) + "\n");
    }
    return kExitOk;
  }
  if (a.positional.size() != 1) throw UsageError("'describe' needs one PLUGIN name (or --all)");
  const auto& name = a.positional[0];
  const LoadedPlugin* p = registry.declared(name);  // a declaration needs no code
  if (!p) {
    if (auto c = registry.conflict(name)) {
      std::cerr << "kinelab: error: plugin '" << name << "' is provided by two libraries, " << c->first.string()
                << " and " << c->second.string() << "; both are refused\n";
    } else {
      std::cerr << "kinelab: error: unknown plugin '" << name << "'" << did_you_mean(name, registry.names())
                << "; 'kinelab plugins' lists the available plugins\n";
    }
    return kExitUsage;
  }
  std::cout << (a.markdown ? describe_markdown(p->info()) : a.json ? describe_json(*p) : describe_text(*p));
  return kExitOk;
}

// Usage, config and other errors as the CLI reports them.
template <class Command>
int with_cli_errors(Command command) {
  try {
    return command();
  } catch (const UsageError& e) {
    std::cerr << "kinelab: error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const ConfigError& e) {
    print_diagnostics(e);
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "kinelab: error: " << e.what() << "\n";
    return kExitStageFailed;
  }
}

}  // namespace

int run_cli_command(const std::vector<std::string>& args, PluginRegistry& registry) {
  return with_cli_errors([&]() -> int {
    std::vector<std::string> text{"kinelab"};
    text.insert(text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& t : text) argv.push_back(t.data());
    argv.push_back(nullptr);
    const Args a = parse_args(static_cast<int>(text.size()), argv.data());
    if (a.command != "run" || a.help) throw UsageError("a trial worker runs 'run' commands only");
    refuse_foreign_options(a);
    return cmd_run(a, registry);
  });
}

int run_cli(int argc, char** argv) {
  return with_cli_errors([&]() -> int {
    if (argc > 1 && std::string(argv[1]) == "batch") return run_batch_command(argc - 1, argv + 1);
    // Hidden: the long-lived process that runs a batch's trials (trial_worker.hpp).
    if (argc > 1 && std::string(argv[1]) == "trial-worker") return run_trial_worker(argc - 1, argv + 1);
    // A command that is not built in may be a tool of its own beside the program.
    if (argc > 1 && std::find(kCommands.begin(), kCommands.end(), std::string(argv[1])) == kCommands.end() &&
        std::string(argv[1]) != "help")
      if (const auto program = external_command(argv[1])) return exec_external_command(*program, argc, argv);
    const Args a = parse_args(argc, argv);
    if (a.command == "--version") {
      std::cout << "kinelab " << host_version() << " (" << describe_abi(current_abi_record()) << ")\n";
      return kExitOk;
    }
    if (a.command.empty()) {
      std::cout << kMainHelp;
      return a.help ? kExitOk : kExitUsage;
    }
    if (a.command == "help") {
      std::cout << kMainHelp;
      return kExitOk;
    }
    if (a.help) {
      if (a.command == "run") std::cout << kRunHelp;
      else if (a.command == "validate") std::cout << kValidateHelp;
      else if (a.command == "plugins") std::cout << kPluginsHelp;
      else if (a.command == "describe") std::cout << kDescribeHelp;
      else throw UsageError("unknown command '" + a.command + "'" + did_you_mean(a.command, kCommands));
      return kExitOk;
    }
    refuse_foreign_options(a);
    if (a.command == "run") {
      PluginRegistry registry;
      return cmd_run(a, registry);
    }
    if (a.command == "validate") return cmd_validate(a);
    if (a.command == "plugins") return cmd_plugins(a);
    if (a.command == "describe") return cmd_describe(a);
    throw UsageError("unknown command '" + a.command + "'" + did_you_mean(a.command, kCommands) +
                     "; see 'kinelab --help'");
  });
}

}  // namespace kinelab::host
