// Start-up of the CLI with the full bundle: `kinelab plugins` and `kinelab validate
// configs/hurdling.yaml`, each run as its own process, lazy (manifests; only the libraries
// the config uses are loaded) against KINELAB_LOAD_ALL=1 (every library loaded, as before
// manifests), side by side in one benchmark run. Two bundles: the stock bundle, and the
// stock bundle plus stand-ins for a VTK renderer and a Qt digitizer (the host test
// fixtures fixture.vtk_points and fixture.qt_text, built into this benchmark's folder).
//
// Prints, per command, the wall-clock time and the CPU time of the child process (user +
// system, from wait4: on a busy machine the wall clock also counts waiting for a core) and
// the ratios load-all / lazy.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "../support/peer_run.hpp"

extern char** environ;

namespace {

/// The environment of this process without KINELAB_PLUGIN_PATH, KINELAB_LOAD_ALL and
/// LD_DEBUG, plus `extra`.
std::vector<std::string> child_env(const std::vector<std::string>& extra) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string s(*e);
    if (s.rfind("KINELAB_PLUGIN_PATH=", 0) == 0 || s.rfind("KINELAB_LOAD_ALL=", 0) == 0 || s.rfind("LD_DEBUG", 0) == 0)
      continue;
    env.push_back(s);
  }
  env.insert(env.end(), extra.begin(), extra.end());
  return env;
}

/// Runs the CLI with `args` and `env`, output to /dev/null; throws unless it exits 0.
/// Returns the child's CPU time (user + system) in seconds.
double run_cli(const std::vector<std::string>& args, const std::vector<std::string>& env) {
  std::vector<char*> argv{const_cast<char*>(KINELAB_CLI)};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<char*> envp;
  for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, KINELAB_CLI, &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error(std::string("cannot start " KINELAB_CLI ": ") + std::strerror(rc));
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(std::string(KINELAB_CLI " ") + args[0] + " failed");
  auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

/// Child CPU seconds per command of each benchmark's last run, by name.
std::map<std::string, double> g_child_cpu_s;

struct Case {
  const char* command;  ///< "plugins" or "validate"
  bool load_all;
  bool heavy;  ///< the VTK and Qt stand-ins too
};

std::vector<std::string> args_of(const Case& c) {
  if (std::string(c.command) == "plugins") return {"plugins"};
  return {"validate", KINELAB_SOURCE_DIR "/configs/hurdling.yaml"};
}

std::vector<std::string> env_of(const Case& c) {
  // The stock bundle is found next to the CLI; the stand-ins through KINELAB_PLUGIN_PATH.
  std::vector<std::string> extra{std::string("KINELAB_PLUGIN_PATH=") + (c.heavy ? KINELAB_BENCH_HEAVY_DIR : "")};
  if (c.load_all) extra.push_back("KINELAB_LOAD_ALL=1");
  return child_env(extra);
}

std::string name_of(const Case& c) {
  return std::string("Startup/") + c.command + (c.heavy ? "/bundle+vtk+qt" : "/bundle") + (c.load_all ? "/load_all" : "/lazy");
}

void BM_Startup(benchmark::State& state, Case c) {
  const auto args = args_of(c);
  const auto env = env_of(c);
  double cpu_s = 0;
  for (auto _ : state) cpu_s += run_cli(args, env);
  const double per_command = cpu_s / static_cast<double>(state.iterations());
  state.counters["child_cpu_ms"] = per_command * 1e3;
  g_child_cpu_s[name_of(c)] = per_command;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::vector<Case> cases;
    for (const char* command : {"plugins", "validate"})
      for (bool heavy : {false, true})
        for (bool load_all : {false, true}) cases.push_back({command, load_all, heavy});
    for (const auto& c : cases) {
      run_cli(args_of(c), env_of(c));  // fails early, and warms the page cache
      benchmark::RegisterBenchmark(name_of(c).c_str(), BM_Startup, c)->UseRealTime()->Unit(benchmark::kMillisecond);
    }
    benchmark::Initialize(&argc, argv);
    kinelab::bench::RecordingReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();

    std::printf("\n%-50s %12s %12s %8s   %12s %12s %8s\n", "start-up per command", "wall: lazy", "load all", "ratio",
                "CPU: lazy", "load all", "ratio");
    for (const auto& c : cases) {
      if (c.load_all) continue;
      Case all = c;
      all.load_all = true;
      const double lazy_s = reporter.real_s(name_of(c)), all_s = reporter.real_s(name_of(all));
      const std::string what = std::string("kinelab ") + (std::string(c.command) == "plugins" ? "plugins" : "validate hurdling.yaml") +
                               (c.heavy ? ", bundle + VTK + Qt" : ", bundle");
      const double lazy_cpu = g_child_cpu_s[name_of(c)], all_cpu = g_child_cpu_s[name_of(all)];
      std::printf("%-50s %9.1f ms %9.1f ms %7.2fx   %9.1f ms %9.1f ms %7.2fx\n", what.c_str(), lazy_s * 1e3, all_s * 1e3,
                  all_s / lazy_s, lazy_cpu * 1e3, all_cpu * 1e3, all_cpu / lazy_cpu);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
