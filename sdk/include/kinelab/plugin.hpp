#pragma once
/// \file
/// The plugin interface. A plugin library holds one plugin: a class derived from
/// kinelab::Plugin, exported with KINELAB_PLUGIN(ClassName) in exactly one source file.
/// See docs/writing-a-plugin.md and sdk/examples/segment_length/.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <boost/config.hpp>
// BOOST_DLL_ALIAS (alias.hpp) uses nothing of a filesystem, but alias.hpp includes
// boost/dll/config.hpp, which pulls in Boost.Filesystem's headers unless
// BOOST_DLL_USE_STD_FS is defined. Defining it here keeps a plugin's build free of
// Boost.Filesystem and of a compile definition on kinelab::sdk; the host defines it itself
// (PRIVATE) for the Boost.DLL loader it uses.
#ifndef BOOST_DLL_USE_STD_FS
#define BOOST_DLL_USE_STD_FS
#endif
#include <boost/dll/alias.hpp>

#include "kinelab/abi.hpp"
#include "kinelab/data.hpp"
#include "kinelab/data/body_model.hpp"
#include "kinelab/description.hpp"
#include "kinelab/error.hpp"
#include "kinelab/params.hpp"
#include "kinelab/sdk_export.hpp"

namespace kinelab {

/// What a plugin does; decides where `kinelab plugins` lists it. Zero is "invalid".
enum class PluginKind { invalid = 0, input, calibration, synchronisation, reconstruction,
                        conditioning, metric, events, renderer, exporter };
/// "input", "calibration", ... as users see it.
KINELAB_SDK_EXPORT std::string_view to_string(PluginKind kind);

/// How many values a port takes or gives.
enum class Multiplicity { invalid = 0, one, optional, many };

/// An input or output of a plugin.
struct PortSpec {
  std::string name;                   ///< e.g. "points", "calibration"
  DataKind kind = DataKind::invalid;  ///< what it carries
  Multiplicity count = Multiplicity::one;
  std::string doc;                    ///< one line
};

/// Everything the host and the docs know about a plugin, declared once by the plugin.
/// Layout rule (docs/architecture.md, "Growing the contract"): `struct_size` stays first and
/// keeps its default, so it records the layout the plugin was compiled with; new members are
/// appended at the end only, with defaults, in a new minor. The host refuses a declaration
/// whose struct_size is not its own sizeof(PluginInfo).
struct PluginInfo {
  std::uint32_t struct_size = sizeof(PluginInfo);  ///< leave the default: the layout's size
  std::string name;     ///< "family.name", e.g. "reconstruct.dlt"
  PluginKind kind = PluginKind::invalid;
  std::string version;  ///< the plugin's own version, e.g. "1.0.0"
  std::string summary;  ///< one line
  std::string doc;      ///< longer description (Markdown), may be empty
  std::vector<PortSpec> inputs;
  std::vector<PortSpec> outputs;
  std::vector<ParamSpec> params;
  bool needs_model = false;  ///< the config must name a body model
  // ---- SDK 0.3: appended; keep new members below, each with a default ----
  // SDK 0.4: needs_display (the struct's layout changed: a 0.3 plugin is refused by the ABI check).
  /// The plugin draws through an X server, offscreen or not (VTK on Debian has only X and
  /// aborts the process without one). Without a display the host starts a virtual one
  /// (Xvfb) for the run, or refuses before the first stage with advice. Leave it false for
  /// an interactive window: check StageSetup::display_available in create() instead.
  bool needs_display = false;
};

/// The data delivered to a stage, by input port.
class KINELAB_SDK_EXPORT Inputs {
 public:
  /// No values on any port.
  Inputs();
  Inputs(const Inputs& other);
  Inputs(Inputs&& other) noexcept;
  Inputs& operator=(const Inputs& other);
  Inputs& operator=(Inputs&& other) noexcept;
  ~Inputs();

  /// Values delivered to `port` (empty when none).
  const std::vector<Data>& port(std::string_view name) const;
  /// The single value of a `one` port; throws Error when absent.
  template <class T> std::shared_ptr<const T> one(std::string_view name) const {
    auto p = optional<T>(name);
    if (!p) throw Error("input port '" + std::string(name) + "' received no data");
    return p;
  }
  /// The value of an `optional` port, or nullptr.
  template <class T> std::shared_ptr<const T> optional(std::string_view name) const {
    for (const auto& d : port(name))
      if (auto p = std::get_if<std::shared_ptr<const T>>(&d)) return *p;
    return nullptr;
  }
  /// All values of a `many` port, in the order of the config's `inputs:`.
  template <class T> std::vector<std::shared_ptr<const T>> all(std::string_view name) const {
    std::vector<std::shared_ptr<const T>> out;
    for (const auto& d : port(name))
      if (auto p = std::get_if<std::shared_ptr<const T>>(&d)) out.push_back(*p);
    return out;
  }
  /// Used by the host.
  void add(const std::string& port, Data value);

 private:
  struct Impl;                  // the values by port
  std::unique_ptr<Impl> impl_;  // pimpl; null while no value was added
};

/// What a stage gives, by output port.
class KINELAB_SDK_EXPORT Outputs {
 public:
  /// Nothing added yet.
  Outputs();
  Outputs(const Outputs& other);
  Outputs(Outputs&& other) noexcept;
  Outputs& operator=(const Outputs& other);
  Outputs& operator=(Outputs&& other) noexcept;
  ~Outputs();

  /// Adds a value to output `port` (call several times for a `many` port).
  template <class T> void add(const std::string& port, std::shared_ptr<const T> value) {
    add_data(port, Data(std::move(value)));
  }
  template <class T> void add(const std::string& port, std::shared_ptr<T> value) {
    add_data(port, Data(std::shared_ptr<const T>(std::move(value))));
  }
  void add_data(const std::string& port, Data value);
  /// Everything added, in order.
  const std::vector<std::pair<std::string, Data>>& items() const;

 private:
  struct Impl;                  // the values added, in order
  std::unique_ptr<Impl> impl_;  // pimpl; null while nothing was added
};

/// Log levels.
enum class LogLevel { invalid = 0, debug, info, warn, error };

/// The host's logger for one stage. The host owns the sinks (spdlog lives in the host only).
class KINELAB_SDK_EXPORT Logger {
 public:
  virtual ~Logger();
  virtual void log(LogLevel level, std::string_view message) = 0;
  void debug(std::string_view m) { log(LogLevel::debug, m); }
  void info(std::string_view m) { log(LogLevel::info, m); }
  void warn(std::string_view m) { log(LogLevel::warn, m); }
  void error(std::string_view m) { log(LogLevel::error, m); }
};

/// What the host gives a plugin when it builds a stage (at validation and before a run).
struct StageSetup {
  std::string stage_id;                 ///< the config's `id`
  std::filesystem::path config_dir;     ///< folder of the config file
  const BodyModel* model = nullptr;     ///< the config's body model, or nullptr
  /// A display can be used (DISPLAY or WAYLAND_DISPLAY is set and not empty), also at
  /// `validate` time: an interactive plugin refuses here, clearly, in CI or over ssh.
  bool display_available = false;
};

/// A file a stage of this run wrote (StageContext::run_artifacts).
struct RunArtifact {
  std::filesystem::path path;  ///< absolute
  std::string name;            ///< relative to the output folder, as the stage asked for it
  std::string stage;           ///< id of the stage that wrote it
  std::string description;     ///< as the stage gave it
};

/// What the host gives a stage while it runs. Only the host implements it (and test fakes):
/// new methods are appended at the END only, as virtuals with a default in the SDK, so a
/// plugin compiled against an older header calls the same slots and every fake compiles.
class KINELAB_SDK_EXPORT StageContext {
 public:
  virtual ~StageContext();
  /// The config's `id` of this stage.
  virtual const std::string& stage_id() const = 0;
  /// This stage's logger.
  virtual Logger& log() = 0;
  /// The config's body model, or nullptr.
  virtual const BodyModel* model() const = 0;
  /// Threads the stage may use (>= 1).
  virtual unsigned threads() const = 0;
  /// Writes `relative_name` in the output folder atomically (temporary file, then rename)
  /// and records it as an artifact of this stage; returns the final path. The file gets that
  /// name when the stage ends, flushed to disk with the stage's other files, so a stage does
  /// not read its own artifact back; later stages find it in place. Throws Error when the
  /// name would leave the output folder or overwrite an input of the run.
  virtual std::filesystem::path write_artifact(const std::string& relative_name,
                                               const std::string& description,
                                               const std::function<void(std::ostream&)>& write) = 0;
  /// Same, for writers that need a file name (e.g. VTK's): `write` receives the temporary
  /// path to write to; the host renames it when the stage ends (as above).
  virtual std::filesystem::path write_artifact_file(
      const std::string& relative_name, const std::string& description,
      const std::function<void(const std::filesystem::path& temp_path)>& write) = 0;

  // ---- SDK 0.3: appended; keep new methods below, each with a default ----

  /// Reports progress: `fraction` of the stage's work done (0..1) and a short `text`
  /// ("frame 1200 of 5000"). Call it as often as is convenient: the host rate-limits it
  /// (one updating line on a terminal, a log line every few seconds otherwise).
  /// Default: nothing.
  virtual void progress(double fraction, std::string_view text);
  /// True once the user asked the run to stop (SIGINT, SIGTERM). A long stage checks it
  /// between chunks of work and then returns or throws; the host discards its outputs and
  /// ends the run as interrupted. Default: false.
  virtual bool stop_requested() const;
  /// True when a display can be used (DISPLAY or WAYLAND_DISPLAY set). Default: false.
  virtual bool display_available() const;

  // ---- SDK 0.5: appended (a 0.5 plugin may call it, so a 0.4 host refuses 0.5 plugins, and
  // while the major is 0 a 0.5 host refuses 0.4 ones; keep new methods below, each with a default ----

  /// The files written so far in this run (by the stages that ran before this one, and by
  /// this one), in the order they were written. A stage that gathers what others made (a
  /// report embedding figures) reads them here; the config's `after:` makes it run after
  /// stages it takes no data from (docs/config.md). Default: none.
  virtual std::vector<RunArtifact> run_artifacts() const;
};

/// One configured stage of a pipeline.
class KINELAB_SDK_EXPORT Stage {
 public:
  virtual ~Stage();
  /// Runs the stage over its inputs. Throw DataError for bad data; the host reports it with
  /// the stage id and plugin name and stops the run with exit status 1.
  virtual Outputs run(const Inputs& inputs, StageContext& ctx) = 0;
  /// Called at `validate` time (and before a run), in run order, with what will arrive on
  /// each input port; returns what this stage will give on its output ports. Check
  /// parameters against the real inputs here (camera and landmark names) and throw
  /// ParamError(param, [key,] message) for a mistake: the host reports it at the
  /// parameter's (or the map key's) line. Read at most a file's header here, never its
  /// data. The default describes nothing: every output is "unknown" downstream.
  virtual OutputDescriptions describe(const InputDescriptions& inputs) const;
};

/// A plugin: a declaration and a factory of stages.
class KINELAB_SDK_EXPORT Plugin {
 public:
  virtual ~Plugin();
  /// The declaration. Must return the same object every time.
  virtual const PluginInfo& info() const = 0;
  /// Builds a stage from parameters the host has checked against info().params. Throw
  /// ParamError for what the declaration cannot express (e.g. a landmark the model lacks).
  /// Called at `validate` time too, so do not read input files here.
  virtual std::unique_ptr<Stage> create(const Params& params, const StageSetup& setup) const = 0;
};

/// Signature of the factory every plugin library exports under the alias
/// `kinelab_create_plugin`.
using PluginFactory = std::unique_ptr<Plugin>();

}  // namespace kinelab

/// Exports `PluginClass` (default-constructible, derived from kinelab::Plugin) from this
/// library: the ABI record `kinelab_abi` and the factory alias `kinelab_create_plugin`.
/// Use it once per plugin library, at global scope.
#define KINELAB_PLUGIN(PluginClass)                                                        \
  extern "C" BOOST_SYMBOL_EXPORT const ::kinelab::AbiRecord kinelab_abi;                   \
  extern "C" BOOST_SYMBOL_EXPORT const ::kinelab::AbiRecord kinelab_abi =                  \
      ::kinelab::current_abi_record();                                                     \
  namespace kinelab_plugin_entry {                                                         \
  inline std::unique_ptr<::kinelab::Plugin> create_plugin() {                              \
    return std::make_unique<PluginClass>();                                                \
  }                                                                                        \
  }                                                                                        \
  BOOST_DLL_ALIAS(kinelab_plugin_entry::create_plugin, kinelab_create_plugin)
