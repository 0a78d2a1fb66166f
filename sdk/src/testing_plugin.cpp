// kinelab::testing::PluginUnderTest and StageResult: loading a plugin as the host does,
// building a stage from params checked by the host's own code, running it.
#include <algorithm>
#include <cstring>
#include <map>
#include <mutex>

#include <boost/dll/shared_library.hpp>

#include "kinelab/testing.hpp"

namespace kinelab::testing {
namespace {

// Libraries the kit loaded, never unloaded: outputs, exceptions and stages a plugin made
// hold pointers into its code (vtables, deleters) that must stay valid.
std::shared_ptr<boost::dll::shared_library> open_library(const std::filesystem::path& file) {
  static std::mutex mutex;
  static auto* libraries = new std::map<std::filesystem::path, std::shared_ptr<boost::dll::shared_library>>();
  std::lock_guard lock(mutex);
  if (auto it = libraries->find(file); it != libraries->end()) return it->second;
  auto lib = std::make_shared<boost::dll::shared_library>();
  boost::dll::fs::error_code ec;
  lib->load(file, ec, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  if (ec) throw LoadError(file, "cannot load the library: " + ec.message());
  libraries->emplace(file, lib);
  return lib;
}

}  // namespace

struct LoadError::Impl {
  std::filesystem::path file;
  std::string reason;
};

LoadError::LoadError(std::filesystem::path file, std::string reason)
    : Error(file.string() + ": " + reason),
      impl_(std::make_shared<const Impl>(Impl{std::move(file), std::move(reason)})) {}
const std::filesystem::path& LoadError::file() const noexcept { return impl_->file; }
const std::string& LoadError::reason() const noexcept { return impl_->reason; }
LoadError::~LoadError() = default;

PluginUnderTest PluginUnderTest::load(const std::filesystem::path& file_in) {
  std::error_code fec;
  const auto file = std::filesystem::weakly_canonical(file_in, fec);
  if (!std::filesystem::is_regular_file(file)) throw LoadError(file, "no such plugin library");
  auto lib = open_library(file);
  // The host's order and reasons (framework PluginRegistry::load): the ABI record first,
  // before anything in the library is called.
  if (!lib->has("kinelab_abi"))
    throw LoadError(file, "no kinelab_abi record (not built with KINELAB_PLUGIN from the kinelab SDK)");
  const auto& raw = lib->get<const AbiRecord>("kinelab_abi");
  if (raw.magic != kAbiMagic)
    throw LoadError(file, "its kinelab_abi record has a wrong magic number (not a kinelab plugin)");
  AbiRecord record{};
  std::memcpy(&record, &raw, std::min<std::size_t>(sizeof record, raw.record_size));
  if (auto why = abi_mismatch(record, current_abi_record())) throw LoadError(file, *why);
  if (!lib->has("kinelab_create_plugin"))
    throw LoadError(file, "no kinelab_create_plugin factory (use KINELAB_PLUGIN(YourPlugin) in one source file)");
  std::unique_ptr<Plugin> plugin;
  try {
    plugin = lib->get_alias<PluginFactory>("kinelab_create_plugin")();
  } catch (const std::exception& e) {
    throw LoadError(file, std::string("its plugin constructor threw: ") + e.what());
  } catch (...) {
    throw LoadError(file, "its plugin constructor threw a non-standard exception");
  }
  if (!plugin) throw LoadError(file, "its factory returned no plugin");
  // The deleter holds the library (which is never unloaded anyway).
  return PluginUnderTest(std::shared_ptr<const Plugin>(plugin.release(), [lib](const Plugin* p) { delete p; }));
}

struct PluginUnderTest::Impl {
  std::shared_ptr<const Plugin> plugin;
};

PluginUnderTest::PluginUnderTest(std::shared_ptr<const Plugin> plugin) {
  if (!plugin) throw Error("PluginUnderTest needs a plugin");
  impl_ = std::make_shared<const Impl>(Impl{std::move(plugin)});
}
const Plugin& PluginUnderTest::plugin() const { return *impl_->plugin; }
const PluginInfo& PluginUnderTest::info() const { return impl_->plugin->info(); }

namespace {

// The host's checks (kinelab::check_params); the first problem as the ParamError the host's
// message would be.
Params checked_params(const PluginInfo& info, const ParamValues& given, const std::string& stage_id,
                      const std::filesystem::path& config_dir) {
  const auto base = config_dir.empty() ? std::filesystem::current_path() : config_dir;
  const Value with(Value::Map(given.begin(), given.end()));
  CheckedParams checked = check_params(info.name, stage_id, info.params, with, base);
  if (!checked.problems.empty()) throw ParamError(checked.problems.front().param, checked.problems.front().message);
  return Params(std::move(checked.values));
}

std::unique_ptr<Stage> build_stage(const Plugin& plugin, const Params& params, const StageSetup& setup) {
  const auto& info = plugin.info();
  if (info.needs_model && !setup.model)
    throw Error("plugin " + info.name + " needs a body model: add 'model: models/<name>.yaml' to the config");
  auto stage = plugin.create(params, setup);
  if (!stage) throw Error("plugin " + info.name + " built no stage for '" + setup.stage_id + "'");
  return stage;
}

}  // namespace

Params PluginUnderTest::params(const ParamValues& given, const std::filesystem::path& config_dir) const {
  return checked_params(info(), given, "test", config_dir);
}

std::unique_ptr<Stage> PluginUnderTest::create(const ParamValues& given, const StageSetup& setup) const {
  return build_stage(plugin(), checked_params(info(), given, setup.stage_id, setup.config_dir), setup);
}

std::unique_ptr<Stage> PluginUnderTest::create(const ParamValues& given, const BodyModel* model) const {
  return create(given, StageSetup{"test", std::filesystem::current_path(), model});
}

StageResult PluginUnderTest::run(const ParamValues& given, const PortData& inputs, TestContext& ctx) const {
  const StageSetup setup{ctx.stage_id(), ctx.config_dir(), ctx.model()};
  const Params params = checked_params(info(), given, setup.stage_id, setup.config_dir);
  auto stage = build_stage(plugin(), params, setup);
  // As the host does: the files a stage reads (path params) are inputs no artifact may overwrite.
  for (const auto& spec : info().params) {
    if (!params.has(spec.name)) continue;
    if (spec.type == ParamType::path) ctx.add_input_file(params.path(spec.name));
    if (spec.type == ParamType::path_map)
      for (const auto& [k, p] : params.path_map(spec.name)) ctx.add_input_file(p);
  }
  Inputs in;
  for (const auto& [port, data] : inputs) in.add(port, data);
  const auto lines_before = ctx.log_lines().size();
  const auto progress_before = ctx.progress_calls().size();
  const auto artifacts_before = ctx.artifacts().size();
  StageResult result;
  result.outputs = stage->run(in, ctx);
  auto lines = ctx.log_lines();
  result.log.assign(lines.begin() + static_cast<std::ptrdiff_t>(lines_before), lines.end());
  auto progress = ctx.progress_calls();
  result.progress.assign(progress.begin() + static_cast<std::ptrdiff_t>(progress_before), progress.end());
  auto artifacts = ctx.artifacts();
  result.artifacts.assign(artifacts.begin() + static_cast<std::ptrdiff_t>(artifacts_before), artifacts.end());
  return result;
}

StageResult PluginUnderTest::run(const ParamValues& given, const PortData& inputs, const BodyModel* model) const {
  TestContext ctx;
  ctx.set_model(model);
  return run(given, inputs, ctx);
}

const SeriesSet& StageResult::series(std::string_view port) const { return *one<SeriesSet>(port); }

Eigen::VectorXd StageResult::column(std::string_view name, std::string_view port) const {
  const SeriesSet& s = series(port);
  const auto c = s.index(name);
  if (!c) throw Error("output '" + std::string(port) + "' has no series '" + std::string(name) + "'");
  return s.values.col(*c);
}

bool StageResult::logged(LogLevel level, std::string_view text) const {
  for (const auto& l : log)
    if (l.level == level && l.message.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace kinelab::testing
