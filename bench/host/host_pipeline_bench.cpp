// The host's own cost: a pipeline of 1 and of 50 pass-through stages over a 100 000-frame,
// 40-landmark Points3D, run through the real host API (load_pipeline_config ->
// PluginRegistry::scan -> validate_pipeline -> run_pipeline into an OutputFolder).
//
// Prints the per-stage overhead (run time / stages, and the marginal cost (T50 - T1) / 49),
// proves from the host's log sink that no stage received a copy ("copies between stages: 0"),
// and times the peer: one deep copy of that Points3D, what a copying host would pay per stage.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

#include <benchmark/benchmark.h>
#include <spdlog/sinks/base_sink.h>
#include <spdlog/spdlog.h>

#include <kinelab/host/output_folder.hpp>
#include <kinelab/host/pipeline_config.hpp>
#include <kinelab/host/pipeline_runner.hpp>
#include <kinelab/host/pipeline_validator.hpp>
#include <kinelab/host/plugin_registry.hpp>

#include "address_message.hpp"
#include "synthetic_points3d.hpp"

namespace {

namespace fs = std::filesystem;
using kinelab::bench::Points3dAddress;

/// A log sink that keeps, per stage id, the Points3D addresses the bench plugins logged.
/// The host formats a stage's messages as "[<stage id>] <message>".
class AddressSink final : public spdlog::sinks::base_sink<std::mutex> {
 public:
  std::map<std::string, Points3dAddress> produced, received, handed;
  void clear() {
    std::lock_guard lock(mutex_);
    produced.clear();
    received.clear();
    handed.clear();
  }

 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    const std::string_view text(msg.payload.data(), msg.payload.size());
    if (text.size() < 3 || text[0] != '[') return;
    const auto close = text.find("] ");
    if (close == std::string_view::npos) return;
    const std::string stage(text.substr(1, close - 1));
    if (auto a = kinelab::bench::parse_address_message(text, "produced")) produced[stage] = *a;
    if (auto a = kinelab::bench::parse_address_message(text, "received")) received[stage] = *a;
    if (auto a = kinelab::bench::parse_address_message(text, "handed")) handed[stage] = *a;
  }
  void flush_() override {}
};

/// A folder under the system temp dir, removed at the end.
class ScratchDir {
 public:
  ScratchDir() {
    std::random_device rd;
    for (int i = 0; i < 100 && path_.empty(); ++i) {
      auto p = fs::temp_directory_path() / ("kinelab-bench-host-" + std::to_string(rd()));
      if (fs::create_directory(p)) path_ = p;
    }
    if (path_.empty()) throw std::runtime_error("cannot create a temporary folder");
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

/// The YAML of a chain: input -> pass_1 -> ... -> pass_<stages>.
std::string chain_config(int stages, bool copy) {
  std::string y = "kinelab: 1\nname: host_bench_" + std::to_string(stages) + "\nplugin_paths: [\"" +
                  std::string(KINELAB_BENCH_PLUGIN_DIR) + "\"]\nstages:\n";
  y += "  - id: input\n    use: bench.synthetic_points3d\n    with: {frames: " +
       std::to_string(kinelab::bench::kBenchFrames) + ", landmarks: " +
       std::to_string(kinelab::bench::kBenchLandmarks) + ", fps: 100}\n";
  for (int i = 1; i <= stages; ++i) {
    y += "  - id: pass_" + std::to_string(i) + "\n    use: bench.passthrough\n    inputs: [" +
         (i == 1 ? std::string("input") : "pass_" + std::to_string(i - 1)) + "]\n";
    if (copy) y += "    with: {copy: true}\n";
  }
  return y;
}

/// One validated pipeline with everything it needs to run, built by the real host API.
class BenchPipeline {
 public:
  BenchPipeline(int stages, bool copy) : stages_(stages) {
    const fs::path config = scratch_.path() / "pipeline.yaml";
    std::ofstream(config) << chain_config(stages, copy);
    kinelab::host::PipelineConfig cfg = kinelab::host::load_pipeline_config(config);
    for (const auto& dir : cfg.plugin_paths) registry_.scan({dir, kinelab::host::SearchOrigin::config});
    for (const auto& r : registry_.refused()) std::fprintf(stderr, "warning: %s\n", r.text().c_str());
    pipeline_ = std::make_unique<kinelab::host::ValidatedPipeline>(kinelab::host::validate_pipeline(std::move(cfg), registry_));
    out_ = std::make_unique<kinelab::host::OutputFolder>(scratch_.path() / "out", pipeline_->input_files);
    sink_ = std::make_shared<AddressSink>();
    log_ = std::make_shared<spdlog::logger>("host-bench", sink_);
    log_->set_level(spdlog::level::info);  // as timed: the host's info lines, not the plugins' debug lines
  }

  /// Runs the pipeline once; throws when it fails.
  void run() {
    const auto result = kinelab::host::run_pipeline(*pipeline_, *out_, kinelab::host::RunOptions{1}, log_);
    if (!result.ok) throw std::runtime_error(result.error);
  }

  /// What one run with the plugins' debug lines on showed about the Points3D objects.
  struct CopyCheck {
    int stages_reporting = 0;  ///< pass-through stages that logged what they received
    int host_copies = 0;       ///< boundaries where a stage received another object than its upstream handed on
    int distinct_objects = 0;  ///< different Points3D objects (or coordinate storages) the pass-through stages received
  };

  /// Runs once and compares, for every boundary input -> pass_1 -> ... -> pass_N, the object
  /// the upstream stage handed on with the one the downstream stage received.
  CopyCheck check_copies() {
    sink_->clear();
    log_->set_level(spdlog::level::debug);
    run();
    log_->set_level(spdlog::level::info);
    CopyCheck c;
    std::vector<Points3dAddress> distinct;
    auto lookup = [](const std::map<std::string, Points3dAddress>& m, const std::string& id) -> const Points3dAddress* {
      auto it = m.find(id);
      return it == m.end() ? nullptr : &it->second;
    };
    for (int i = 1; i <= stages_; ++i) {
      const Points3dAddress* upstream =
          i == 1 ? lookup(sink_->produced, "input") : lookup(sink_->handed, "pass_" + std::to_string(i - 1));
      const Points3dAddress* received = lookup(sink_->received, "pass_" + std::to_string(i));
      if (!upstream || !received) continue;
      ++c.stages_reporting;
      if (!(*received == *upstream)) ++c.host_copies;
      if (std::find(distinct.begin(), distinct.end(), *received) == distinct.end()) distinct.push_back(*received);
    }
    c.distinct_objects = static_cast<int>(distinct.size());
    return c;
  }

 private:
  int stages_;
  ScratchDir scratch_;
  kinelab::host::PluginRegistry registry_;  // outlives the pipeline, whose stages point into it
  std::unique_ptr<kinelab::host::ValidatedPipeline> pipeline_;
  std::unique_ptr<kinelab::host::OutputFolder> out_;
  std::shared_ptr<AddressSink> sink_;
  std::shared_ptr<spdlog::logger> log_;
};

/// Per-iteration wall-clock and CPU seconds of one benchmark.
struct Timing {
  double real_s = -1.0;  ///< wall clock (negative: did not run)
  double cpu_s = -1.0;   ///< CPU time of the benchmark thread
};

/// Keeps the per-iteration times of every benchmark that ran (median over repetitions).
class CollectingReporter final : public benchmark::ConsoleReporter {
 public:
  /// Colours only on a terminal.
  CollectingReporter() : ConsoleReporter(isatty(fileno(stdout)) ? OO_Defaults : OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs)
      if (r.run_type == Run::RT_Iteration && r.iterations > 0 && !r.error_occurred) {
        const double n = static_cast<double>(r.iterations);
        times_[r.benchmark_name()].push_back({r.real_accumulated_time / n, r.cpu_accumulated_time / n});
      }
    ConsoleReporter::ReportRuns(runs);
  }
  /// Median times of `name` over its repetitions.
  Timing timing(const std::string& name) const {
    auto it = times_.find(name);
    if (it == times_.end() || it->second.empty()) return {};
    auto v = it->second;
    Timing t;
    std::sort(v.begin(), v.end(), [](const Timing& a, const Timing& b) { return a.real_s < b.real_s; });
    t.real_s = v[v.size() / 2].real_s;
    std::sort(v.begin(), v.end(), [](const Timing& a, const Timing& b) { return a.cpu_s < b.cpu_s; });
    t.cpu_s = v[v.size() / 2].cpu_s;
    return t;
  }

 private:
  std::map<std::string, std::vector<Timing>> times_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  try {
    std::map<int, std::unique_ptr<BenchPipeline>> pipelines;
    for (int stages : {1, 50}) pipelines[stages] = std::make_unique<BenchPipeline>(stages, false);

    // The proof, from the host's own log sink: every stage received the object its upstream
    // stage handed on, so all 50 saw the one object the input stage made.
    const auto check = pipelines[50]->check_copies();
    std::printf("copies between stages: %d (%d of 50 pass-through stages reported; %d distinct Points3D object seen)\n",
                check.host_copies, check.stages_reporting, check.distinct_objects);
    // The control: stages that copy are seen to hand on other objects, so the addresses do
    // tell objects apart (the host still copies nothing between them).
    const auto control = BenchPipeline(3, true).check_copies();
    std::printf("control, 3 stages with copy: true: %d distinct Points3D objects seen, copies between stages: %d\n",
                control.distinct_objects, control.host_copies);
    if (check.host_copies != 0 || check.stages_reporting != 50 || check.distinct_objects != 1 ||
        control.distinct_objects != 3 || control.host_copies != 0 || control.stages_reporting != 3) {
      std::fprintf(stderr, "error: copy check failed\n");
      return 1;
    }
    std::fflush(stdout);

    for (int stages : {1, 50})
      benchmark::RegisterBenchmark(("host_pipeline/pass_through_stages:" + std::to_string(stages)).c_str(),
                                   [p = pipelines[stages].get()](benchmark::State& state) {
                                     for (auto _ : state) p->run();
                                   })
          ->Unit(benchmark::kMicrosecond)
          ->UseRealTime();
    const auto source = std::make_shared<const kinelab::Points3D>(kinelab::bench::make_synthetic_points3d(
        kinelab::bench::kBenchFrames, kinelab::bench::kBenchLandmarks, 100.0));
    benchmark::RegisterBenchmark("peer/deep_copy_points3d", [source](benchmark::State& state) {
      for (auto _ : state) {
        kinelab::Points3D copy(*source);
        benchmark::DoNotOptimize(copy.xyz_m.data());
        benchmark::ClobberMemory();
      }
    })->Unit(benchmark::kMillisecond)->UseRealTime();

    CollectingReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();

    const Timing t1 = reporter.timing("host_pipeline/pass_through_stages:1/real_time");
    const Timing t50 = reporter.timing("host_pipeline/pass_through_stages:50/real_time");
    const Timing copy = reporter.timing("peer/deep_copy_points3d/real_time");
    if (t1.real_s < 0 || t50.real_s < 0) return 0;  // filtered out by --benchmark_filter
    const double bytes = static_cast<double>(source->xyz_m.size() * sizeof(double) +
                                             source->residual_px.size() * sizeof(double) +
                                             source->cameras_used.size() * sizeof(std::uint8_t));
    std::printf("\nPoints3D: %lld frames x %lld landmarks (%.1f MB)\n",
                static_cast<long long>(kinelab::bench::kBenchFrames),
                static_cast<long long>(kinelab::bench::kBenchLandmarks), bytes / 1e6);
    std::printf("%-66s %12s %12s\n", "", "wall clock", "CPU");
    auto row = [](const char* what, double real_s, double cpu_s) {
      std::printf("%-66s %9.2f us %9.2f us\n", what, real_s * 1e6, cpu_s * 1e6);
    };
    row("run time / stages,  1 pass-through stage  (2 with the input)", t1.real_s / 2, t1.cpu_s / 2);
    row("run time / stages, 50 pass-through stages (51 with the input)", t50.real_s / 51, t50.cpu_s / 51);
    const double per_stage_real_s = (t50.real_s - t1.real_s) / 49.0;
    const double per_stage_cpu_s = (t50.cpu_s - t1.cpu_s) / 49.0;
    row("per-stage overhead (T50 - T1) / 49", per_stage_real_s, per_stage_cpu_s);
    if (copy.real_s > 0) {
      row("peer: one deep copy of the Points3D (a copying host, per stage)", copy.real_s, copy.cpu_s);
      std::printf("one deep copy / per-stage overhead: %.0fx (wall clock), %.0fx (CPU)\n",
                  copy.real_s / per_stage_real_s, copy.cpu_s / per_stage_cpu_s);
    }
    std::printf("copies between stages: %d\n", check.host_copies);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
