#include "kinelab/host/pipeline_runner.hpp"

#include <cxxabi.h>

#include <chrono>
#include <cstdlib>
#include <map>
#include <memory>
#include <sstream>
#include <thread>
#include <typeinfo>

#include <kinelab/number_text.hpp>

#include "kinelab/host/display.hpp"
#include "kinelab/host/progress_reporter.hpp"
#include "kinelab/host/stop_signal.hpp"

namespace kinelab::host {
namespace {

/// The host's Logger for one stage: messages go to the host's sinks, prefixed with the id
/// (after erasing the stage's progress line from the terminal).
class StageLogger final : public Logger {
 public:
  StageLogger(std::shared_ptr<spdlog::logger> log, std::string id, ProgressReporter& progress)
      : log_(std::move(log)), id_(std::move(id)), progress_(progress) {}
  void log(LogLevel level, std::string_view message) override {
    progress_.clear_line();
    const auto lvl = level == LogLevel::debug  ? spdlog::level::debug
                     : level == LogLevel::warn  ? spdlog::level::warn
                     : level == LogLevel::error ? spdlog::level::err
                                                : spdlog::level::info;
    log_->log(lvl, "[{}] {}", id_, message);
  }

 private:
  std::shared_ptr<spdlog::logger> log_;
  std::string id_;
  ProgressReporter& progress_;
};

class HostStageContext final : public StageContext {
 public:
  HostStageContext(std::string id, const BodyModel* model, unsigned threads, OutputFolder& out,
                   std::shared_ptr<spdlog::logger> log, ProgressReporter& progress)
      : id_(std::move(id)),
        model_(model),
        threads_(threads),
        out_(out),
        progress_(progress),
        logger_(std::move(log), id_, progress),
        display_(host::display_available()) {}
  const std::string& stage_id() const override { return id_; }
  Logger& log() override { return logger_; }
  const BodyModel* model() const override { return model_; }
  unsigned threads() const override { return threads_; }
  std::filesystem::path write_artifact(const std::string& name, const std::string& description,
                                       const std::function<void(std::ostream&)>& write) override {
    return out_.write(name, id_, description, write);
  }
  std::filesystem::path write_artifact_file(const std::string& name, const std::string& description,
                                            const std::function<void(const std::filesystem::path&)>& write) override {
    return out_.write_file(name, id_, description, write);
  }
  void progress(double fraction, std::string_view text) override { progress_.report(fraction, text); }
  bool stop_requested() const override { return host::stop_requested(); }
  bool display_available() const override { return display_; }
  std::vector<RunArtifact> run_artifacts() const override {
    std::vector<RunArtifact> out;
    for (const auto& a : out_.artifacts()) out.push_back({out_.dir() / a.path, a.path.generic_string(), a.stage, a.description});
    return out;
  }

 private:
  std::string id_;
  const BodyModel* model_;
  unsigned threads_;
  OutputFolder& out_;
  ProgressReporter& progress_;
  StageLogger logger_;
  bool display_;
};

/// The C++ name of a type, demangled ("kinelab::DataError", "std::out_of_range").
std::string type_name(const std::type_info* type) {
  if (!type) return "an unknown type";
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> name(abi::__cxa_demangle(type->name(), nullptr, nullptr, &status), std::free);
  return status == 0 && name ? std::string(name.get()) : std::string(type->name());
}

/// What a stage threw: message and C++ type.
struct Thrown {
  std::string message;
  std::string type;
};

std::string check_outputs(const PluginInfo& info, const Outputs& outputs) {
  std::map<std::string, int> counts;
  for (const auto& item : outputs.items()) {
    // Named references, not a structured binding: clang 14 cannot capture a binding in a lambda.
    const auto& port = item.first;
    const auto& data = item.second;
    auto spec = std::find_if(info.outputs.begin(), info.outputs.end(), [&](const PortSpec& p) { return p.name == port; });
    if (spec == info.outputs.end()) return "it returned data on undeclared output port '" + port + "'";
    if (kind_of(data) != spec->kind)
      return "it returned " + std::string(to_string(kind_of(data))) + " on output port '" + port + "', declared " +
             std::string(to_string(spec->kind));
    const bool null = std::visit([](const auto& p) { return p == nullptr; }, data);
    if (null) return "it returned a null value on output port '" + port + "'";
    ++counts[port];
  }
  for (const auto& spec : info.outputs) {
    const int n = counts[spec.name];
    if (spec.count == Multiplicity::one && n != 1)
      return "it returned " + std::to_string(n) + " values on output port '" + spec.name + "', declared exactly one";
    if (spec.count == Multiplicity::optional && n > 1)
      return "it returned " + std::to_string(n) + " values on output port '" + spec.name + "', declared at most one";
  }
  return {};
}

/// A virtual display for the run when a stage needs one and there is none (PluginInfo::
/// needs_display); it is stopped when the run ends, however it ends. Returns an error text
/// when it cannot be had (the validator refuses earlier when Xvfb is missing).
std::string provide_display(const ValidatedPipeline& pipeline, std::unique_ptr<VirtualDisplay>& display,
                            spdlog::logger& log) {
  std::string ids;
  for (const auto& vs : pipeline.stages)
    if (vs.plugin->info().needs_display) ids += (ids.empty() ? "'" : ", '") + vs.config->id + "'";
  if (ids.empty()) return {};
  try {
    display = virtual_display_unless_x("stages " + ids);
  } catch (const std::exception& e) {
    return e.what();
  }
  if (display)
    log.info("no display: started a virtual display {} ({}, pid {}) for {}", display->name(),
             display->executable().string(), display->pid(), ids);
  return {};
}

/// Ends the run as interrupted at stage `vs` (`rec`: its record when it ran, else null).
RunResult& interrupted(RunResult& result, const ValidatedStage& vs, const PluginInfo& info,
                       std::chrono::steady_clock::time_point run_start, StageRecord* rec) {
  result.interrupted = true;
  result.interrupted_stage = vs.config->id;
  result.error = std::string("interrupted by ") + stop_signal_name() + (rec ? " during" : " before") + " stage '" +
                 vs.config->id + "' (" + info.name + ")";
  if (rec) {
    rec->interrupted = true;
    result.stages.push_back(*rec);
  }
  result.duration_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
  return result;
}

}  // namespace

std::string summarize(const Data& data) {
  std::ostringstream s;
  std::visit(
      [&](const auto& p) {
        using T = std::decay_t<decltype(*p)>;
        s << to_string(data_kind_v<T>);
        if constexpr (std::is_same_v<T, Points2D>)
          s << " '" << p->camera << "': " << p->frames() << " frames x " << p->landmark_count() << " landmarks at "
            << number_text(p->fps) << " Hz";
        else if constexpr (std::is_same_v<T, Points3D>)
          s << ": " << p->frames() << " frames x " << p->landmark_count() << " landmarks at " << number_text(p->fps)
            << " Hz";
        else if constexpr (std::is_same_v<T, CameraSet>)
          s << ": " << p->cameras.size() << " cameras";
        else if constexpr (std::is_same_v<T, SeriesSet>)
          s << ": " << p->series.size() << " series x " << p->frames() << " samples at " << number_text(p->fps)
            << " Hz";
        else if constexpr (std::is_same_v<T, EventList>)
          s << ": " << p->events.size() << " events";
        else if constexpr (std::is_same_v<T, ImageSequence>)
          s << " '" << p->camera << "': " << p->frame_count << " frames at " << number_text(p->fps) << " Hz, "
            << p->width_px << "x" << p->height_px << " px, " << (p->is_video() ? "video" : "image files");
        else if constexpr (std::is_same_v<T, AnalogSet>)
          s << ": " << p->channel_count() << " channels x " << p->samples() << " samples at "
            << number_text(p->rate_hz) << " Hz, " << p->force_plates.size()
            << (p->force_plates.size() == 1 ? " force plate" : " force plates");
      },
      data);
  return s.str();
}

RunResult run_pipeline(const ValidatedPipeline& pipeline, OutputFolder& out, const RunOptions& options,
                       const std::shared_ptr<spdlog::logger>& log) {
  using clock = std::chrono::steady_clock;
  RunResult result;
  const auto run_start = clock::now();
  std::unique_ptr<VirtualDisplay> display;  // before the first stage; ends with the run
  if (auto failure = provide_display(pipeline, display, *log); !failure.empty()) {
    result.error = failure;
    return result;
  }
  const unsigned threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  // Outputs of the stages that ran, each kept until the last stage that takes it has run.
  std::map<std::string, Outputs> produced;
  std::map<std::string, std::size_t> last_use;
  for (std::size_t i = 0; i < pipeline.stages.size(); ++i)
    for (const auto& ref : pipeline.stages[i].config->inputs) last_use[ref.stage] = i;
  for (std::size_t index = 0; index < pipeline.stages.size(); ++index) {
    const auto& vs = pipeline.stages[index];
    const PluginInfo& info = vs.plugin->info();
    StageRecord rec;
    rec.id = vs.config->id;
    rec.plugin = info.name;
    rec.plugin_version = info.version;
    rec.library = vs.plugin->file;
    Inputs inputs;
    for (const auto& route : vs.routes)  // routed by port name at validation
      for (const auto& [port, data] : produced.at(route.stage).items())
        if (port == route.output_port) inputs.add(route.input_port, data);  // shares, never copies
    // A stop between two stages: the next one does not start.
    if (stop_requested()) return interrupted(result, vs, info, run_start, nullptr);
    ProgressReporter progress(vs.config->id, options.progress);
    HostStageContext ctx(vs.config->id, pipeline.model.get(), threads, out, log, progress);
    log->info("stage '{}' ({}) ...", vs.config->id, info.name);
    const auto start = clock::now();
    std::string failure;
    std::string failure_type;
    Outputs outputs;
    // The plugin boundary: everything a plugin throws is turned into a message and a type
    // name here, while its library is loaded.
    // The stage's files are flushed together when it ends (OutputFolder::begin_group), and
    // reach their names before the next stage, which may read them, starts.
    out.begin_group();
    try {
      outputs = vs.stage->run(inputs, ctx);
      failure = check_outputs(info, outputs);
    } catch (const std::exception& e) {
      failure = e.what();
      failure_type = type_name(&typeid(e));
    } catch (...) {
      failure = "a non-standard exception was thrown";
      failure_type = type_name(abi::__cxa_current_exception_type());
    }
    try {
      out.end_group();  // also after a failure: what it finished writing stays, as it always did
    } catch (const std::exception& e) {
      if (failure.empty()) failure = e.what(), failure_type = type_name(&typeid(e));
    }
    progress.finish();
    rec.duration_s = std::chrono::duration<double>(clock::now() - start).count();
    // Whatever the stage did after a stop request (return early, throw), its outputs are
    // not used and the run ends here.
    if (stop_requested()) {
      rec.error = failure;  // what the stage threw when it saw the request, if anything
      rec.error_type = failure_type;
      return interrupted(result, vs, info, run_start, &rec);
    }
    if (!failure.empty()) {
      rec.error = failure;
      rec.error_type = failure_type;
      result.error = "stage '" + vs.config->id + "' (" + info.name + ") failed: " +
                     (failure_type.empty() ? "" : failure_type + ": ") + failure;
      result.stages.push_back(rec);
      result.duration_s = std::chrono::duration<double>(clock::now() - run_start).count();
      return result;
    }
    for (const auto& [port, data] : outputs.items()) rec.outputs.push_back(port + ": " + summarize(data));
    rec.ok = true;
    if (options.on_stage_outputs) options.on_stage_outputs(vs.config->id, outputs);
    log->info("stage '{}' done in {} s", vs.config->id, fixed_text(rec.duration_s, 3));
    result.stages.push_back(rec);
    if (last_use.count(vs.config->id)) produced.emplace(vs.config->id, std::move(outputs));
    for (auto it = produced.begin(); it != produced.end();)
      it = last_use.at(it->first) <= index ? produced.erase(it) : std::next(it);
  }
  result.ok = true;
  result.duration_s = std::chrono::duration<double>(clock::now() - run_start).count();
  return result;
}

}  // namespace kinelab::host
