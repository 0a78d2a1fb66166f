#include "kinelab/host/pipeline_validator.hpp"

#include <algorithm>
#include <functional>
#include <set>

#include "kinelab/host/body_model_loader.hpp"
#include "kinelab/host/display.hpp"
#include "kinelab/host/param_checker.hpp"
#include "kinelab/host/suggest.hpp"
#include "kinelab/host/yaml_value.hpp"

namespace kinelab::host {
namespace {

std::string ports_text(const std::vector<PortSpec>& ports) {
  if (ports.empty()) return "no inputs";
  std::string s;
  for (const auto& p : ports) {
    s += (s.empty() ? "" : ", ") + p.name + " (" + std::string(to_string(p.kind)) +
         (p.count == Multiplicity::many ? ", many" : p.count == Multiplicity::optional ? ", optional" : "") + ")";
  }
  return s;
}

class Validator {
 public:
  Validator(ValidatedPipeline& out, const PluginRegistry& registry) : out_(out), registry_(registry) {}

  SourceLocation at(const Value& v) const { return location_of(v, out_.config.file); }

  SourceLocation param_location(const StageConfig& st, const std::string& param) const {
    for (const auto& [name, origin] : st.overridden)
      if (name == param) return {{}, 0, 0, origin};
    if (const Value* v = st.with.is_map() ? st.with.find(param) : nullptr)
      return v->key_line > 0 ? SourceLocation{out_.config.file, v->key_line, v->key_column, {}} : at(*v);
    return st.with_where;
  }

  void run() {
    for (const auto& d : out_.config.problems) sink_.error(d.where, d.message);
    for (std::size_t i = 0; i < out_.config.plugin_paths.size(); ++i)
      if (!std::filesystem::is_directory(out_.config.plugin_paths[i]))
        sink_.error(out_.config.plugin_path_where[i],
                    "plugin folder " + out_.config.plugin_paths[i].string() +
                        " does not exist (plugin_paths are relative to the config file)");
    out_.input_files.push_back(out_.config.file);
    if (out_.config.model) {
      try {
        out_.model = std::make_shared<const BodyModel>(load_body_model(*out_.config.model));
        out_.input_files.push_back(*out_.config.model);
      } catch (const ConfigError& e) {
        // Problems inside the model file name that file; say which config asked for it.
        sink_.error(out_.config.model_where, "cannot use body model " + out_.config.model->string() + ":");
        for (const auto& d : e.diagnostics()) sink_.error(d.where, d.message);
      }
    }
    std::vector<ValidatedStage> stages;
    for (const auto& st : out_.config.stages) stages.push_back(check_stage(st));
    check_inputs(stages);
    auto order = topological_order(stages);
    if (sink_.empty()) build_stages(stages);
    sink_.throw_if_any();
    for (auto i : order) out_.stages.push_back(std::move(stages[i]));
  }

 private:
  ValidatedStage check_stage(const StageConfig& st) {
    ValidatedStage vs;
    vs.config = &st;
    if (st.use.empty()) return vs;
    vs.plugin = registry_.find(st.use);
    if (!vs.plugin) {
      if (auto c = registry_.conflict(st.use)) {
        sink_.error(st.use_where, "plugin '" + st.use + "' is provided by two libraries, " + c->first.string() +
                                      " and " + c->second.string() + "; both are refused, remove one");
      } else {
        std::string msg = "unknown plugin '" + st.use + "'" + did_you_mean(st.use, registry_.names());
        if (!registry_.refused().empty())
          msg += "; " + std::to_string(registry_.refused().size()) +
                 (registry_.refused().size() == 1 ? " plugin library was" : " plugin libraries were") +
                 " refused (see 'kinelab plugins')";
        sink_.error(st.use_where, msg + "; 'kinelab plugins' lists the available plugins");
      }
      return vs;
    }
    const PluginInfo& info = vs.plugin->info();
    std::vector<std::string> declared;
    for (const auto& p : info.params) declared.push_back(p.name);
    std::map<std::string, Value> values;
    if (st.with.is_map()) {
      for (const auto& [name, v] : st.with.as_map()) {
        auto spec = std::find_if(info.params.begin(), info.params.end(), [&](const ParamSpec& p) { return p.name == name; });
        if (spec == info.params.end()) {
          std::string known;
          for (const auto& d : declared) known += (known.empty() ? "" : ", ") + d;
          sink_.error(param_location(st, name), "unknown parameter '" + name + "' for plugin " + info.name +
                                                    did_you_mean(name, declared) +
                                                    (known.empty() ? "; it takes no parameters" : "; it takes: " + known));
          continue;
        }
        if (v.is_null() && !spec->required_) continue;  // "param:" with no value = use the default (below)
        if (auto why = check_param_value(*spec, v)) {
          sink_.error(at_value(st, name, v), "parameter '" + name + "' of " + info.name + ": " + *why);
          continue;
        }
        Value resolved = resolve_paths(*spec, v, out_.config.dir);
        record_input_files(*spec, resolved);
        values[name] = std::move(resolved);
      }
    }
    for (const auto& spec : info.params) {
      if (values.count(spec.name)) continue;
      const Value* given = st.with.is_map() ? st.with.find(spec.name) : nullptr;
      if (given && !given->is_null()) continue;  // already reported
      if (spec.default_) {
        values[spec.name] = resolve_paths(spec, *spec.default_, out_.config.dir);
        record_input_files(spec, values[spec.name]);
      } else if (spec.required_) {
        sink_.error(st.with_where, "stage '" + st.id + "' (" + info.name + ") is missing required parameter '" +
                                       spec.name + "' (" + describe_param(spec) + "): " + spec.doc);
      }
    }
    if (info.needs_model && !out_.config.model)
      sink_.error(st.use_where, "plugin " + info.name + " needs a body model: add 'model: models/<name>.yaml' to the config");
    vs.params = Params(std::move(values));
    return vs;
  }

  SourceLocation at_value(const StageConfig& st, const std::string& name, const Value& v) const {
    for (const auto& [n, origin] : st.overridden)
      if (n == name) return {{}, 0, 0, origin};
    return at(v);
  }

  void record_input_files(const ParamSpec& spec, const Value& v) {
    if (spec.type == ParamType::path) out_.input_files.emplace_back(v.as_string());
    if (spec.type == ParamType::path_map)
      for (const auto& [k, e] : v.as_map()) out_.input_files.emplace_back(e.as_string());
  }

  void check_inputs(std::vector<ValidatedStage>& stages) {
    std::vector<std::string> ids;
    for (const auto& s : stages) ids.push_back(s.config->id);
    auto index_of = [&](const std::string& id) -> int {
      for (std::size_t i = 0; i < stages.size(); ++i)
        if (stages[i].config->id == id) return static_cast<int>(i);
      return -1;
    };
    for (auto& target : stages) {
      const StageConfig& st = *target.config;
      std::map<std::string, int> arriving;  // input port -> number of values (2 = "more than one")
      std::set<std::string> seen_refs;
      for (const auto& ref : st.inputs) {
        if (!seen_refs.insert(ref.stage).second) {
          sink_.error(ref.where, "stage '" + ref.stage + "' is listed twice in the inputs of '" + st.id + "'");
          continue;
        }
        const int src = index_of(ref.stage);
        if (src < 0) {
          sink_.error(ref.where, "unknown stage '" + ref.stage + "' in the inputs of '" + st.id + "'" +
                                     did_you_mean(ref.stage, ids));
          continue;
        }
        if (ref.stage == st.id) {
          sink_.error(ref.where, "stage '" + st.id + "' lists itself as an input (a cycle)");
          continue;
        }
        if (!target.plugin || !stages[src].plugin) continue;
        const PluginInfo& tinfo = target.plugin->info();
        const PluginInfo& sinfo = stages[src].plugin->info();
        if (sinfo.outputs.empty()) {
          sink_.error(ref.where, "stage '" + ref.stage + "' (" + sinfo.name + ") gives no data, so it cannot be an input of '" + st.id + "'");
          continue;
        }
        for (const auto& out_port : sinfo.outputs) {
          auto in_port = std::find_if(tinfo.inputs.begin(), tinfo.inputs.end(),
                                      [&](const PortSpec& p) { return p.kind == out_port.kind; });
          if (in_port == tinfo.inputs.end()) {
            // A source may give several kinds; it is an error only when none of them fits.
            const bool any_fits = std::any_of(sinfo.outputs.begin(), sinfo.outputs.end(), [&](const PortSpec& o) {
              return std::any_of(tinfo.inputs.begin(), tinfo.inputs.end(), [&](const PortSpec& i) { return i.kind == o.kind; });
            });
            if (!any_fits) {
              sink_.error(ref.where, "stage '" + ref.stage + "' (" + sinfo.name + ") gives " + ports_text(sinfo.outputs) +
                                         ", but " + tinfo.name + " takes " + ports_text(tinfo.inputs));
              break;
            }
            continue;
          }
          target.port_for_kind[out_port.kind] = in_port->name;
          arriving[in_port->name] += out_port.count == Multiplicity::many ? 2 : 1;
        }
      }
      if (!target.plugin) continue;
      for (const auto& port : target.plugin->info().inputs) {
        const int n = arriving.count(port.name) ? arriving[port.name] : 0;
        if (port.count == Multiplicity::one && n == 0)
          sink_.error(st.use_where, "stage '" + st.id + "' (" + target.plugin->info().name + ") needs input '" + port.name +
                                        "' (" + std::string(to_string(port.kind)) + ": " + port.doc +
                                        "); list a stage that gives " + std::string(to_string(port.kind)) + " in its inputs");
        if ((port.count == Multiplicity::one || port.count == Multiplicity::optional) && n > 1)
          sink_.error(st.use_where, "stage '" + st.id + "' (" + target.plugin->info().name + ") takes one " +
                                        std::string(to_string(port.kind)) + " on input '" + port.name +
                                        "', but its inputs give more than one");
      }
    }
  }

  std::vector<std::size_t> topological_order(const std::vector<ValidatedStage>& stages) {
    std::map<std::string, std::size_t> index;
    for (std::size_t i = 0; i < stages.size(); ++i) index.emplace(stages[i].config->id, i);  // first of duplicates
    std::vector<int> state(stages.size(), 0);  // 0 new, 1 on stack, 2 done
    std::vector<std::size_t> order, stack;
    bool reported = false;
    std::function<void(std::size_t)> visit = [&](std::size_t i) {
      if (state[i] == 2) return;
      if (state[i] == 1) return;
      state[i] = 1;
      stack.push_back(i);
      for (const auto& ref : stages[i].config->inputs) {
        auto it = index.find(ref.stage);
        if (it == index.end() || it->second == i) continue;
        if (state[it->second] == 1) {
          if (!reported) {
            std::string path;
            auto from = std::find(stack.begin(), stack.end(), it->second);
            for (auto s = from; s != stack.end(); ++s) path += stages[*s].config->id + " -> ";
            path += stages[it->second].config->id;
            sink_.error(ref.where, "the inputs form a cycle: " + path);
            reported = true;
          }
          continue;
        }
        visit(it->second);
      }
      stack.pop_back();
      state[i] = 2;
      order.push_back(i);
    };
    for (std::size_t i = 0; i < stages.size(); ++i) visit(i);
    return order;
  }

  void build_stages(std::vector<ValidatedStage>& stages) {
    for (auto& vs : stages) {
      if (!vs.plugin) continue;
      StageSetup setup{vs.config->id, out_.config.dir, out_.model.get(), display_available()};
      const PluginInfo& info = vs.plugin->info();
      try {
        std::unique_ptr<Stage> built = vs.plugin->plugin->create(vs.params, setup);
        if (!built) {
          sink_.error(vs.config->use_where, "plugin " + info.name + " built no stage for '" + vs.config->id + "'");
          continue;
        }
        auto lib = vs.plugin->library;
        vs.stage = std::shared_ptr<Stage>(built.release(), [lib](Stage* s) { delete s; });
      } catch (const ParamError& e) {
        sink_.error(param_location(*vs.config, e.param()),
                    "parameter '" + e.param() + "' of stage '" + vs.config->id + "' (" + info.name + "): " + e.what());
      } catch (const std::exception& e) {
        sink_.error(vs.config->with_where, "stage '" + vs.config->id + "' (" + info.name + ") refused its parameters: " + e.what());
      } catch (...) {
        sink_.error(vs.config->with_where, "stage '" + vs.config->id + "' (" + info.name + ") threw a non-standard exception while being built");
      }
    }
  }

  ValidatedPipeline& out_;
  const PluginRegistry& registry_;
  DiagnosticSink sink_;
};

}  // namespace

const ValidatedStage* ValidatedPipeline::find(const std::string& id) const {
  for (const auto& s : stages)
    if (s.config->id == id) return &s;
  return nullptr;
}

ValidatedPipeline validate_pipeline(PipelineConfig config, const PluginRegistry& registry) {
  ValidatedPipeline out;
  out.config = std::move(config);
  Validator(out, registry).run();
  return out;
}

}  // namespace kinelab::host
