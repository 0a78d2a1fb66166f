#include "kinelab/host/batch_command.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <thread>

#include <kinelab/number_text.hpp>

#include "kinelab/host/batch_report.hpp"
#include "kinelab/host/cli.hpp"
#include "kinelab/host/config_error.hpp"
#include "kinelab/host/output_folder.hpp"
#include "kinelab/host/pipeline_config.hpp"
#include "kinelab/host/pipeline_validator.hpp"
#include "kinelab/host/plugin_registry.hpp"
#include "kinelab/host/run_fingerprint.hpp"
#include "kinelab/host/run_record.hpp"
#include "kinelab/host/sha256.hpp"
#include "kinelab/host/slurm_script.hpp"
#include "kinelab/host/stop_signal.hpp"
#include "kinelab/host/suggest.hpp"
#include "kinelab/host/trial_process.hpp"
#include "kinelab/host/trials_table.hpp"
#include "kinelab/host/worker_pool.hpp"

namespace kinelab::host {
namespace {

constexpr const char* kBatchHelp = R"(Usage: kinelab batch CONFIG --trials TRIALS.csv --out DIR [options]
       kinelab batch CONFIG --trials TRIALS.csv --out DIR --emit-slurm FILE [slurm options]
       kinelab batch CONFIG --trials TRIALS.csv --out DIR --merge

Runs CONFIG once per row of TRIALS.csv. The column 'trial' names the trial and its
output folder DIR/<trial>; every column NAME is the value of ${trial.NAME} in the
config (${trial.NAME:-DEFAULT} when the cell is empty or the column absent).
Every trial is checked before any runs; a problem in any is printed as
FILE:LINE:COLUMN: error: MESSAGE [trials ...] and nothing runs (exit 2).

Trials run --jobs at a time in trial workers: one process per job (the kinelab
program itself) that checks and runs trial after trial exactly as 'kinelab run'
does, its plugins scanned and loaded once; a worker is replaced after 100 trials.
A trial that fails does not stop the others; one whose plugin crashes takes its
worker down only, and a fresh worker runs the rest. DIR/batch.json lists every
trial's status, time and error; DIR/summary.csv has one row per trial with the
values the config's summary: block declares. A rerun reuses a trial whose run.json says ok,
whose files are intact and whose config, variables, parameters, plugin
libraries and input files are unchanged (SHA-256); --force runs every trial again.
Ctrl-C (or SIGTERM) stops the running trials cleanly and records "interrupted";
the next run picks up where it stopped.

Options:
  --trials FILE             the trials table (CSV with a header; column 'trial')
  --out DIR                 the batch's folder (required)
  --jobs N                  trials at a time (default: the number of cores)
  --force                   run every trial, even unchanged complete ones
  --shard K/N               run only part K of N (1 <= K <= N): the trials in rows
                            K, K+N, K+2N, ...; its records go to DIR/shards/K-of-N/
  --merge                   join the shards' records into DIR/batch.json and
                            DIR/summary.csv, as one run over every trial writes them
  --set STAGE.PARAM=VALUE   override a parameter in every trial; repeatable
  --plugin-path DIR         also load plugins from DIR; repeatable
  --quiet                   no progress, only problems
  -h, --help                this help

Slurm (a job array, one task per shard; run --merge when all have finished):
  --emit-slurm FILE         write the sbatch script to FILE and run nothing
  --shards N                array size (default 4)
  --jobs N                  CPUs per task (default 1)
  --time HH:MM:SS           time limit per task (default 01:00:00)
  --mem SIZE                memory per task (default 2G)
  --partition NAME          the partition (default: the cluster's)

Exit status: 0 every trial ok, 1 some trial failed (or, with --merge, a trial of
no shard), 2 usage or config error, 130 interrupted.
)";

class BatchUsage : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct BatchArgs {
  std::string config, trials, out;
  int jobs = 0;
  bool force = false, merge = false, quiet = false, help = false;
  int shard_k = 0, shard_n = 0;
  std::vector<std::string> sets, plugin_paths;
  std::optional<std::string> emit_slurm;
  int shards = 4;
  std::string time = "01:00:00", mem = "2G", partition;
};

int whole_number(const std::string& opt, const std::string& text, int lo, int hi) {
  try {
    std::size_t used = 0;
    const long n = std::stol(text, &used);
    if (used == text.size() && n >= lo && n <= hi) return static_cast<int>(n);
  } catch (const std::exception&) {
  }
  throw BatchUsage(opt + " needs a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got '" +
                   text + "'");
}

BatchArgs parse_batch_args(int argc, char** argv) {
  BatchArgs a;
  const std::vector<std::string> v(argv + 1, argv + argc);
  const std::vector<std::string> opts{"--trials", "--out",   "--jobs", "--force", "--shard", "--merge",  "--set",
                                      "--plugin-path", "--quiet", "--emit-slurm", "--shards", "--time", "--mem",
                                      "--partition", "--help"};
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string& s = v[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= v.size()) throw BatchUsage(s + " needs a value");
      return v[++i];
    };
    if (s == "-h" || s == "--help") a.help = true;
    else if (s == "--trials") a.trials = value();
    else if (s == "--out") a.out = value();
    else if (s == "--jobs") a.jobs = whole_number(s, value(), 1, 1024);
    else if (s == "--force") a.force = true;
    else if (s == "--merge") a.merge = true;
    else if (s == "--quiet") a.quiet = true;
    else if (s == "--set") a.sets.push_back(value());
    else if (s == "--plugin-path") a.plugin_paths.push_back(value());
    else if (s == "--emit-slurm") a.emit_slurm = value();
    else if (s == "--shards") a.shards = whole_number(s, value(), 1, 100000);
    else if (s == "--time") a.time = value();
    else if (s == "--mem") a.mem = value();
    else if (s == "--partition") a.partition = value();
    else if (s == "--shard") {
      const std::string t = value();
      const auto slash = t.find('/');
      if (slash == std::string::npos) throw BatchUsage("--shard needs K/N (e.g. 2/4), got '" + t + "'");
      a.shard_n = whole_number("--shard N", t.substr(slash + 1), 1, 100000);
      a.shard_k = whole_number("--shard K", t.substr(0, slash), 1, a.shard_n);
    } else if (s.size() > 1 && s[0] == '-') {
      throw BatchUsage("unknown option '" + s + "'" + did_you_mean(s, opts) + "; see 'kinelab batch --help'");
    } else if (a.config.empty()) {
      a.config = s;
    } else {
      throw BatchUsage("'batch' takes one CONFIG, got '" + s + "' too");
    }
  }
  if (a.help) return a;
  if (a.config.empty()) throw BatchUsage("'batch' needs a CONFIG file");
  if (a.trials.empty()) throw BatchUsage("'batch' needs --trials TRIALS.csv");
  if (a.out.empty()) throw BatchUsage("'batch' needs --out DIR");
  if (a.merge && (a.shard_n || a.emit_slurm || a.force))
    throw BatchUsage("--merge joins finished shards; it takes no --shard, --emit-slurm or --force");
  if (a.emit_slurm && a.shard_n) throw BatchUsage("--emit-slurm writes a script for every shard; drop --shard");
  return a;
}

// ---- stop requests (Ctrl-C, SIGTERM) ---------------------------------------------------

volatile sig_atomic_t g_stops = 0;
volatile sig_atomic_t g_forward = 0;  // a signal sent to the batch alone (kill), not to its terminal group

extern "C" void on_batch_signal(int, siginfo_t* info, void*) {
  g_stops = g_stops + 1;
  // From the terminal (Ctrl-C) every trial got the signal too; from kill(1) only the batch.
  if (info && info->si_code == SI_USER) g_forward = 1;
}

extern "C" void on_worker_ended(int) {}  // only interrupts the wait (ppoll): a worker ended

/// Installs the handlers and blocks SIGINT, SIGTERM and SIGCHLD outside the pool's wait
/// (ppoll unblocks them), so a request that arrives between two checks is not missed.
/// Returns the mask to wait with.
sigset_t install_batch_signals() {
  struct sigaction ended {};
  ended.sa_handler = on_worker_ended;
  sigemptyset(&ended.sa_mask);
  ended.sa_flags = SA_NOCLDSTOP;
  sigaction(SIGCHLD, &ended, nullptr);
  struct sigaction action {};
  action.sa_sigaction = on_batch_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_SIGINFO;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  sigset_t block, wait_mask;
  sigemptyset(&block);
  for (int sig : {SIGINT, SIGTERM, SIGCHLD}) sigaddset(&block, sig);
  sigprocmask(SIG_BLOCK, &block, &wait_mask);
  for (int sig : {SIGINT, SIGTERM, SIGCHLD}) sigdelset(&wait_mask, sig);
  return wait_mask;
}

// ---- checking every trial ----------------------------------------------------------------

struct CheckedTrial {
  Trial trial;
  std::string fingerprint;
};

struct CheckedBatch {
  std::vector<CheckedTrial> trials;
  std::vector<std::string> summary_names;
  std::filesystem::path config;
  std::string config_sha256;
  std::string name;
};

std::string trial_list(const std::vector<std::string>& names) {
  std::string s = names.size() == 1 ? "trial " : "trials ";
  for (std::size_t i = 0; i < names.size() && i < 5; ++i) s += (i ? ", " : "") + names[i];
  if (names.size() > 5) s += " and " + std::to_string(names.size() - 5) + " more";
  return s;
}

/// Loads and validates the config for every trial; prints every problem (each distinct
/// message once, with the trials it concerns) and returns nullopt when there is one.
std::optional<CheckedBatch> check_trials(const BatchArgs& a, const std::vector<Trial>& trials, PluginRegistry& registry) {
  std::vector<ParamOverride> overrides;
  for (const auto& s : a.sets) overrides.push_back(parse_override(s));
  CheckedBatch b;
  FileHashCache hashes;
  std::vector<std::pair<std::string, std::vector<std::string>>> problems;  // text -> trials, first-seen order
  bool scanned = false;
  // The file is read and parsed once; each trial substitutes its variables into a copy.
  std::optional<ConfigTemplate> config;
  try {
    config = read_config_template(a.config);
  } catch (const ConfigError& e) {
    std::vector<std::string> names;
    for (const auto& t : trials) names.push_back(t.name);
    for (const auto& d : e.diagnostics()) std::cerr << d.text() << " [" << trial_list(names) << "]\n";
    return std::nullopt;
  }
  for (const auto& t : trials) {
    try {
      PipelineConfig cfg = load_pipeline_config(*config, overrides, t.variables);
      if (!scanned) {
        for (const auto& sp : PluginRegistry::default_search_paths()) registry.scan(sp);
        for (const auto& p : cfg.plugin_paths) registry.scan({p, SearchOrigin::config});
        for (const auto& p : a.plugin_paths) registry.scan({std::filesystem::absolute(p), SearchOrigin::command_line});
        for (const auto& r : registry.refused()) std::cerr << "warning: " << r.text() << "\n";
        scanned = true;
        b.config = cfg.file;
        b.config_sha256 = sha256_hex(cfg.text);
        b.name = cfg.name;
        for (const auto& s : cfg.summary) b.summary_names.push_back(s.name);
      }
      const ValidatedPipeline p = validate_pipeline(std::move(cfg), registry);
      b.trials.push_back({t, run_fingerprint(p, hashes).sha256});
    } catch (const ConfigError& e) {
      for (const auto& d : e.diagnostics()) {
        const std::string text = d.text();
        auto it = std::find_if(problems.begin(), problems.end(), [&](const auto& p) { return p.first == text; });
        if (it == problems.end()) problems.push_back({text, {t.name}});
        else it->second.push_back(t.name);
      }
    }
  }
  for (const auto& [text, names] : problems) std::cerr << text << " [" << trial_list(names) << "]\n";
  if (!problems.empty()) return std::nullopt;
  return b;
}

// ---- running ------------------------------------------------------------------------------

std::string duration_text(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const auto total = static_cast<long>(std::lround(s));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", total / 3600, (total / 60) % 60, total % 60);
  return buf;
}

std::string last_error_line(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find("error") != std::string::npos) last = line;
  return last;
}

struct Running {
  std::size_t index;
  std::chrono::steady_clock::time_point start;
};

class BatchRun {
 public:
  BatchRun(const BatchArgs& a, CheckedBatch batch, std::filesystem::path out_dir, std::filesystem::path record_dir,
           WorkerPool& workers)
      : a_(a), b_(std::move(batch)), out_(std::move(out_dir)), records_(std::move(record_dir)), workers_(workers) {
    record_.config_file = b_.config.string();
    record_.config_sha256 = b_.config_sha256;
    record_.trials_file = std::filesystem::absolute(a.trials).lexically_normal().string();
    record_.started_utc = utc_now();
    record_.jobs = a.jobs;
    if (a.shard_n) record_.shard = std::to_string(a.shard_k) + "/" + std::to_string(a.shard_n);
    for (const auto& t : b_.trials) {
      TrialOutcome o;
      o.trial = t.trial.name;
      record_.trials.push_back(o);
    }
    terminal_ = !a.quiet && ::isatty(STDERR_FILENO);
  }

  int run() {
    const auto t0 = std::chrono::steady_clock::now();
    std::filesystem::create_directories(records_);
    std::filesystem::create_directories(out_ / ".batch" / "logs");
    std::vector<std::size_t> pending;
    for (std::size_t i = 0; i < b_.trials.size(); ++i) {
      const auto& t = b_.trials[i];
      auto facts = a_.force ? std::nullopt : read_run_json(out_ / t.trial.name / "run.json", true);
      if (facts && facts->status == "ok" && facts->fingerprint == t.fingerprint && facts->artifacts_intact) {
        auto& o = record_.trials[i];
        o.status = "ok";
        o.reused = true;
        o.run_s = facts->duration_s;
        o.stages_s = facts->stages_s;
        o.fingerprint = facts->fingerprint;
        ++reused_;
      } else {
        pending.push_back(i);
      }
    }
    if (!a_.quiet)
      std::cerr << "batch: " << b_.trials.size() << " trials" << (record_.shard.empty() ? "" : " (shard " + record_.shard + ")")
                << ", " << reused_ << " unchanged and complete, " << pending.size() << " to run, " << a_.jobs
                << " at a time\n";
    write_records(false);
    const sigset_t wait_mask = install_batch_signals();
    WorkerPool& workers = workers_;
    pool_ = &workers;
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const unsigned threads = std::max(1u, cores / static_cast<unsigned>(a_.jobs));
    std::map<pid_t, Running> running;  // by the worker that runs the trial
    std::size_t next = 0;
    bool forwarded = false;
    int stops_seen = 0;
    last_write_ = std::chrono::steady_clock::now();
    run_start_ = std::chrono::steady_clock::now();
    // Hands trials to idle workers (starting workers up to --jobs) until none is idle.
    auto dispatch = [&] {
      while (!g_stops && next < pending.size()) {
        const std::size_t i = pending[next];
        const auto& t = b_.trials[i];
        TrialRequest request;
        request.log_file = out_ / ".batch" / "logs" / (t.trial.name + ".log");
        request.args = {"run", b_.config.string(), "--out", (out_ / t.trial.name).string(), "--quiet", "--threads",
                        std::to_string(threads)};
        auto& args = request.args;
        for (const auto& [k, v] : t.trial.variables.values) args.insert(args.end(), {"--var", k + "=" + v});
        for (const auto& s : a_.sets) args.insert(args.end(), {"--set", s});
        for (const auto& p : a_.plugin_paths)
          args.insert(args.end(), {"--plugin-path", std::filesystem::absolute(p).string()});
        pid_t worker = 0;
        try {
          worker = workers.start_trial(request);
        } catch (const std::exception& e) {
          ++next;
          record_.trials[i].status = "failed";
          record_.trials[i].error = e.what();
          ++failed_;
          continue;
        }
        if (!worker) break;  // every worker busy
        ++next;
        record_.trials[i].status = "running";
        running[worker] = {i, std::chrono::steady_clock::now()};
      }
    };
    while (true) {
      dispatch();
      if (g_stops) workers.close_idle();  // nothing more to hand out: idle workers end
      if (running.empty()) break;
      show_progress(running.size());
      // On a terminal: redraw at least every second (rate, time left).
      const auto ended = workers.wait(terminal_ ? 1000 : -1, wait_mask);
      if (g_stops != stops_seen) {
        stops_seen = g_stops;
        // A kill(1) of the batch reaches no trial: pass it on. A second request ends them now.
        if ((g_forward && !forwarded) || stops_seen > 1) {
          workers.signal_busy(SIGTERM);
          forwarded = true;
        }
        if (!a_.quiet) clear_line(), std::cerr << "batch: stopping; waiting for " << running.size() << " running trials\n";
      }
      // The idle workers get their next trial first, then the ended trials are recorded
      // (run.json read back): a worker does not wait for the batch's bookkeeping.
      const auto end = std::chrono::steady_clock::now();
      std::vector<std::pair<Running, WorkerPool::Ended>> finished;
      for (const auto& e : ended) {
        const auto it = running.find(e.worker);
        if (it == running.end()) continue;
        finished.push_back({it->second, e});
        running.erase(it);
      }
      dispatch();
      for (const auto& [r, e] : finished) finish_trial(r, e.status, e.worker, end);
      const auto now = std::chrono::steady_clock::now();
      if (!ended.empty() && now - last_write_ > std::chrono::seconds(1)) write_records(false);
    }
    workers.finish();
    pool_ = nullptr;
    record_.workers_started = workers.started();
    sigprocmask(SIG_SETMASK, &wait_mask, nullptr);
    const bool interrupted = g_stops > 0;
    for (std::size_t k = next; k < pending.size(); ++k) record_.trials[pending[k]].status = "not_run";
    bool all_ok = true;
    for (const auto& t : record_.trials) all_ok = all_ok && t.status == "ok";
    record_.status = interrupted ? "interrupted" : all_ok ? "ok" : "failed";
    record_.duration_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    clear_line();
    write_records(true);
    if (!a_.quiet || !all_ok) {
      std::cerr << "batch: " << (interrupted ? "interrupted: " : "") << done_ << " ran, " << reused_ << " reused, "
                << failed_ << " failed";
      if (interrupted) std::cerr << ", " << (pending.size() - next) << " not run (rerun the same command to go on)";
      std::cerr << "; " << (records_ / "batch.json").string() << "\n";
    }
    return interrupted ? kExitInterrupted : all_ok ? kExitOk : kExitStageFailed;
  }

 private:
  void finish_trial(const Running& r, int status, pid_t worker, std::chrono::steady_clock::time_point end) {
    auto& o = record_.trials[r.index];
    o.worker = worker;
    const std::string name = b_.trials[r.index].trial.name;
    o.wall_s = std::chrono::duration<double>(end - r.start).count();
    o.exit = describe_wait_status(status);
    const auto facts = read_run_json(out_ / name / "run.json", false);
    if (facts) {
      o.run_s = facts->duration_s;
      o.stages_s = facts->stages_s;
      o.fingerprint = facts->fingerprint;
    }
    const bool exited = WIFEXITED(status);
    if (exited && WEXITSTATUS(status) == 0 && facts && facts->status == "ok") {
      o.status = "ok";
      o.error.clear();
      ++done_;
    } else if ((exited && WEXITSTATUS(status) == kExitInterrupted) ||
               (g_stops && WIFSIGNALED(status) && (WTERMSIG(status) == SIGTERM || WTERMSIG(status) == SIGINT))) {
      o.status = "interrupted";
      o.error = facts && !facts->error.empty() ? facts->error : "interrupted (" + o.exit + ")";
    } else {
      o.status = "failed";
      o.error = facts && !facts->error.empty() && facts->status != "running" ? facts->error : "";
      if (o.error.empty()) {
        const std::string line = last_error_line(out_ / ".batch" / "logs" / (name + ".log"));
        o.error = (o.exit.rfind("killed", 0) == 0 ? "the trial worker was " : "the trial worker ended with ") + o.exit +
                  (line.empty() ? "" : ": " + line);
      }
      ++failed_;
      ++done_;
    }
    if (!terminal_ && !a_.quiet)
      std::cerr << "batch: trial " << name << " " << o.status << " in " << fixed_text(o.wall_s, 2) << " s ("
                << finished() << "/" << b_.trials.size() << ")" << (o.status == "ok" ? "" : ": " + o.error) << "\n";
    if (terminal_ && o.status == "failed") clear_line(), std::cerr << "batch: trial " << name << " failed: " << o.error << "\n";
  }

  std::size_t finished() const { return done_ + reused_; }

  void show_progress(std::size_t running) {
    if (!terminal_) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0.0;
    const std::size_t left = b_.trials.size() - finished();
    std::fprintf(stderr, "\r\033[Kbatch: %zu/%zu done (%zu failed, %zu reused), %zu running, %s trials/s, %s left",
                 finished(), b_.trials.size(), failed_, reused_, running, fixed_text(rate, 2).c_str(),
                 rate > 0 ? duration_text(static_cast<double>(left) / rate).c_str() : "?");
    std::fflush(stderr);
    line_shown_ = true;
  }

  void clear_line() {
    if (!line_shown_) return;
    std::fputs("\r\033[K", stderr);
    line_shown_ = false;
  }

  void write_records(bool with_summary) {
    if (pool_) record_.workers_started = pool_->started();
    write_file_atomically(records_ / "batch.json", batch_json(record_));
    if (with_summary) write_file_atomically(records_ / "summary.csv", summary_csv(record_.trials, b_.summary_names, out_));
    last_write_ = std::chrono::steady_clock::now();
  }

  const BatchArgs& a_;
  CheckedBatch b_;
  std::filesystem::path out_, records_;
  BatchRecord record_;
  WorkerPool& workers_;
  const WorkerPool* pool_ = nullptr;  // while trials run
  bool terminal_ = false, line_shown_ = false;
  std::size_t done_ = 0, failed_ = 0, reused_ = 0;
  std::chrono::steady_clock::time_point last_write_, run_start_;
};

// ---- merging shards -------------------------------------------------------------------

int merge_shards(const BatchArgs& a, const std::vector<Trial>& trials, const std::filesystem::path& out) {
  std::vector<ParamOverride> overrides;
  for (const auto& s : a.sets) overrides.push_back(parse_override(s));
  const PipelineConfig cfg = load_pipeline_config(a.config, overrides, trials.front().variables);
  std::vector<std::string> names;
  for (const auto& s : cfg.summary) names.push_back(s.name);
  std::map<std::string, TrialOutcome> found;
  BatchRecord merged;
  std::error_code ec;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(out / "shards", ec))
    if (std::filesystem::is_regular_file(e.path() / "batch.json")) files.push_back(e.path() / "batch.json");
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    std::cerr << "kinelab: error: no shard records in " << (out / "shards").string()
              << " (run 'kinelab batch ... --shard K/N' for each shard first)\n";
    return kExitStageFailed;
  }
  for (const auto& f : files) {
    const BatchRecord r = read_batch_json(f);
    if (merged.started_utc.empty() || r.started_utc < merged.started_utc) merged.started_utc = r.started_utc;
    merged.duration_s = std::max(merged.duration_s, r.duration_s);
    merged.jobs += r.jobs;
    merged.workers_started += r.workers_started;
    for (const auto& t : r.trials) {
      auto it = found.find(t.trial);
      if (it == found.end() || (it->second.status != "ok" && t.status == "ok")) found[t.trial] = t;
    }
  }
  merged.config_file = cfg.file.string();
  merged.config_sha256 = sha256_hex(cfg.text);
  merged.trials_file = std::filesystem::absolute(a.trials).lexically_normal().string();
  std::vector<std::string> missing;
  bool all_ok = true;
  for (const auto& t : trials) {
    auto it = found.find(t.name);
    TrialOutcome o;
    o.trial = t.name;
    if (it == found.end()) missing.push_back(t.name);
    else o = it->second;
    all_ok = all_ok && o.status == "ok";
    merged.trials.push_back(o);
  }
  merged.status = all_ok ? "ok" : "failed";
  write_file_atomically(out / "batch.json", batch_json(merged));
  write_file_atomically(out / "summary.csv", summary_csv(merged.trials, names, out));
  std::cerr << "batch: merged " << files.size() << " shard records: " << trials.size() << " trials, "
            << std::count_if(merged.trials.begin(), merged.trials.end(), [](const auto& o) { return o.status == "ok"; })
            << " ok; " << (out / "batch.json").string() << ", " << (out / "summary.csv").string() << "\n";
  if (!missing.empty())
    std::cerr << "kinelab: error: " << missing.size() << " trials are in no shard's record (" << trial_list(missing)
              << "); run their shards\n";
  return all_ok ? kExitOk : kExitStageFailed;
}

// ---- the Slurm script ---------------------------------------------------------------

int emit_slurm(const BatchArgs& a, const CheckedBatch& b, const std::filesystem::path& out) {
  SlurmOptions o;
  o.job_name = "kinelab-" + b.name;
  o.shards = a.shards;
  o.cpus_per_task = a.jobs ? a.jobs : 1;
  o.time = a.time;
  o.mem = a.mem;
  o.partition = a.partition;
  std::filesystem::create_directories(out / ".batch");
  o.log_pattern = (out / ".batch" / "slurm-%A_%a.out").string();
  o.command = {own_executable().string(), "batch", b.config.string(), "--trials",
               std::filesystem::absolute(a.trials).lexically_normal().string(), "--out", out.string(), "--quiet"};
  if (a.force) o.command.push_back("--force");
  for (const auto& s : a.sets) o.command.insert(o.command.end(), {"--set", s});
  for (const auto& p : a.plugin_paths) o.command.insert(o.command.end(), {"--plugin-path", std::filesystem::absolute(p).string()});
  const std::filesystem::path file = std::filesystem::absolute(*a.emit_slurm);
  write_file_atomically(file, slurm_script(o));
  std::filesystem::permissions(file, std::filesystem::perms::owner_exec, std::filesystem::perm_options::add);
  std::cout << "wrote " << file.string() << ": " << a.shards << " array tasks over " << b.trials.size()
            << " trials\nsubmit: sbatch " << file.string() << "\nthen:   kinelab batch " << a.config << " --trials "
            << a.trials << " --out " << a.out << " --merge\n";
  return kExitOk;
}

}  // namespace

int run_batch_command(int argc, char** argv) {
  try {
    const BatchArgs a = parse_batch_args(argc, argv);
    if (a.help) {
      std::cout << kBatchHelp;
      return kExitOk;
    }
    const std::vector<Trial> all = read_trials(a.trials);
    for (const auto& t : all)
      if (t.name == "shards" || t.name == "batch.json" || t.name == "summary.csv")
        throw ConfigError({std::filesystem::absolute(a.trials), t.line, 1, {}},
                          "trial name '" + t.name + "' is taken by the batch's own records; rename the trial");
    const std::filesystem::path out = std::filesystem::weakly_canonical(std::filesystem::absolute(a.out));
    if (a.merge) return merge_shards(a, all, out);
    const std::vector<Trial> trials = a.shard_n ? shard_of(all, a.shard_k, a.shard_n) : all;
    BatchArgs run_args = a;
    if (!run_args.jobs) run_args.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    // The running program's own file, even when a rebuild replaced build/bin/kinelab since
    // the batch started: every trial runs the same host as the batch that checked it.
    // The workers start (and scan the plugin bundle) while the batch checks the trials;
    // when the check fails they are sent away unused.
    WorkerPool workers("/proc/self/exe", static_cast<std::size_t>(run_args.jobs));
    if (!a.emit_slurm) workers.prestart(trials.size());
    PluginRegistry registry;
    auto checked = check_trials(a, trials, registry);
    if (!checked) return kExitUsage;
    if (a.emit_slurm) return emit_slurm(a, *checked, out);
    if (trials.empty()) {
      std::cerr << "batch: shard " << a.shard_k << "/" << a.shard_n << " has no trials\n";
    }
    const auto records = a.shard_n ? out / "shards" / (std::to_string(a.shard_k) + "-of-" + std::to_string(a.shard_n)) : out;
    return BatchRun(run_args, std::move(*checked), out, records, workers).run();
  } catch (const BatchUsage& e) {
    std::cerr << "kinelab: error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const ConfigError& e) {
    for (const auto& d : e.diagnostics()) std::cerr << d.text() << "\n";
    return kExitUsage;
  } catch (const std::invalid_argument& e) {  // a bad option value (e.g. a line break in an #SBATCH value)
    std::cerr << "kinelab: error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "kinelab: error: " << e.what() << "\n";
    return kExitStageFailed;
  }
}

}  // namespace kinelab::host
