#include "plugin_harness.hpp"

#include <fstream>
#include <mutex>
#include <stdexcept>

#include "support/stock_plugin.hpp"
#include "support/test_support.hpp"

namespace kinelab::test {
LoadedPlugin::LoadedPlugin(const std::string& target) : plugin_(load_stock_plugin(target)) {}

LoadedPlugin::~LoadedPlugin() = default;

std::unique_ptr<Stage> LoadedPlugin::create(std::map<std::string, Value> values) const {
  return plugin_->create(params_with_defaults(info(), std::move(values)), StageSetup{"test", source_dir(), nullptr});
}

class TestContext::KeepingLogger final : public Logger {
 public:
  void log(LogLevel level, std::string_view message) override {
    const char* names[] = {"invalid", "debug", "info", "warn", "error"};
    lines.push_back(std::string(names[static_cast<int>(level)]) + ": " + std::string(message));
  }
  std::vector<std::string> lines;
};

TestContext::TestContext(std::filesystem::path output_dir, unsigned threads)
    : dir_(std::move(output_dir)), threads_(threads), logger_(std::make_unique<KeepingLogger>()) {}

TestContext::~TestContext() = default;

Logger& TestContext::log() { return *logger_; }

const std::vector<std::string>& TestContext::lines() const { return logger_->lines; }

std::filesystem::path TestContext::write_artifact(const std::string& relative_name, const std::string&,
                                                  const std::function<void(std::ostream&)>& write) {
  const auto path = dir_ / relative_name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error("cannot write " + path.string());
  write(out);
  out.close();
  if (!out) throw Error("cannot write " + path.string());
  artifacts_.push_back(relative_name);
  return path;
}

std::filesystem::path TestContext::write_artifact_file(
    const std::string& relative_name, const std::string&,
    const std::function<void(const std::filesystem::path&)>& write) {
  const auto path = dir_ / relative_name;
  std::filesystem::create_directories(path.parent_path());
  write(path);
  artifacts_.push_back(relative_name);
  return path;
}

Outputs run_plugin(const LoadedPlugin& plugin, std::map<std::string, Value> params,
                   const std::vector<std::pair<std::string, Data>>& inputs, TestContext& ctx) {
  auto stage = plugin.create(std::move(params));
  Inputs in;
  for (const auto& [port, data] : inputs) in.add(port, data);
  return stage->run(in, ctx);
}

std::filesystem::path io_data(const std::string& name) { return source_dir() / "tests" / "io" / "data" / name; }

}  // namespace kinelab::test
