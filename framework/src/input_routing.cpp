#include "kinelab/host/input_routing.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "kinelab/host/suggest.hpp"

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

// One pass over the stages; `sink_` collects the problems.
class InputRouter {
 public:
  explicit InputRouter(DiagnosticSink& sink) : sink_(sink) {}

  void route(std::vector<ValidatedStage>& stages) {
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
        if (!seen_refs.insert(ref.port + "\n" + ref.text()).second) {
          sink_.error(ref.where, "stage '" + ref.text() + "' is listed twice in the inputs of '" + st.id + "'");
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
        const PluginInfo& sinfo = stages[src].plugin->info();
        if (sinfo.outputs.empty()) {
          sink_.error(ref.where, "stage '" + ref.stage + "' (" + sinfo.name + ") gives no data, so it cannot be an input of '" + st.id + "'");
          continue;
        }
        std::vector<PortSpec> outs = sinfo.outputs;
        if (!ref.source_port.empty()) {
          auto o = std::find_if(outs.begin(), outs.end(), [&](const PortSpec& p) { return p.name == ref.source_port; });
          if (o == outs.end()) {
            std::vector<std::string> names;
            for (const auto& p : outs) names.push_back(p.name);
            sink_.error(ref.where, "stage '" + ref.stage + "' (" + sinfo.name + ") has no output port '" + ref.source_port +
                                       "'" + did_you_mean(ref.source_port, names) + "; it gives " + ports_text(outs));
            continue;
          }
          outs = {*o};
        }
        if (ref.port.empty())
          route_by_kind(target, ref, sinfo, outs, arriving);
        else
          route_named(target, ref, sinfo, outs, arriving);
      }
      if (!target.plugin) continue;
      for (const auto& port : target.plugin->info().inputs) {
        const int n = arriving.count(port.name) ? arriving[port.name] : 0;
        if (port.count == Multiplicity::one && n == 0) {
          const auto& ins = target.plugin->info().inputs;
          const bool shared_kind = std::count_if(ins.begin(), ins.end(), [&](const PortSpec& p) { return p.kind == port.kind; }) > 1;
          const std::string kind(to_string(port.kind));
          sink_.error(st.use_where, "stage '" + st.id + "' (" + target.plugin->info().name + ") needs input '" + port.name +
                                        "' (" + kind + ": " + port.doc + "); " +
                                        (shared_kind ? "name a stage for it in the map form, e.g. 'inputs: {" + port.name + ": STAGE}'"
                                                     : "list a stage that gives " + kind + " in its inputs"));
        }
        if ((port.count == Multiplicity::one || port.count == Multiplicity::optional) && n > 1)
          sink_.error(st.use_where, "stage '" + st.id + "' (" + target.plugin->info().name + ") takes one " +
                                        std::string(to_string(port.kind)) + " on input '" + port.name +
                                        "', but its inputs give more than one");
      }
    }
  }

  void add_route(ValidatedStage& target, const InputRef& ref, const PortSpec& out, const PortSpec& in,
                 std::map<std::string, int>& arriving) {
    target.routes.push_back({ref.stage, out.name, in.name});
    arriving[in.name] += out.count == Multiplicity::many ? 2 : 1;
  }

  static std::string names_of(const std::vector<const PortSpec*>& ports) {
    std::string s;
    for (const auto* p : ports) s += (s.empty() ? "" : ", ") + p->name;
    return s;
  }

  // Map form: `port: stage` or `port: stage.out`.
  void route_named(ValidatedStage& target, const InputRef& ref, const PluginInfo& sinfo, const std::vector<PortSpec>& outs,
                   std::map<std::string, int>& arriving) {
    const PluginInfo& tinfo = target.plugin->info();
    const std::string& id = target.config->id;
    auto in = std::find_if(tinfo.inputs.begin(), tinfo.inputs.end(), [&](const PortSpec& p) { return p.name == ref.port; });
    if (in == tinfo.inputs.end()) {
      std::vector<std::string> names;
      for (const auto& p : tinfo.inputs) names.push_back(p.name);
      sink_.error(ref.port_where, "unknown input port '" + ref.port + "' of stage '" + id + "' (" + tinfo.name + ")" +
                                      did_you_mean(ref.port, names) + "; it takes " + ports_text(tinfo.inputs));
      return;
    }
    std::vector<const PortSpec*> fitting;
    for (const auto& o : outs)
      if (o.kind == in->kind) fitting.push_back(&o);
    const std::string kind(to_string(in->kind));
    if (fitting.empty()) {
      sink_.error(ref.where, "input '" + in->name + "' of stage '" + id + "' (" + tinfo.name + ") takes " + kind + ", but '" +
                                 ref.text() + "' (" + sinfo.name + ") gives " + ports_text(outs));
      return;
    }
    if (fitting.size() > 1 && in->count != Multiplicity::many) {
      sink_.error(ref.where, "stage '" + ref.stage + "' (" + sinfo.name + ") gives " + std::to_string(fitting.size()) + " " +
                                 kind + " outputs (" + names_of(fitting) + "), but input '" + in->name + "' of '" + id +
                                 "' takes one; pick one, e.g. '" + ref.stage + "." + fitting.front()->name + "'");
      return;
    }
    for (const auto* o : fitting) add_route(target, ref, *o, *in, arriving);
  }

  // List form: each output goes to the one input port of its kind, when that is unambiguous.
  void route_by_kind(ValidatedStage& target, const InputRef& ref, const PluginInfo& sinfo, const std::vector<PortSpec>& outs,
                     std::map<std::string, int>& arriving) {
    const PluginInfo& tinfo = target.plugin->info();
    const std::string& id = target.config->id;
    std::vector<std::pair<const PortSpec*, std::vector<const PortSpec*>>> by_input;  // input port -> outputs for it
    bool any_fits = false;
    for (const auto& o : outs) {
      std::vector<const PortSpec*> ins;
      for (const auto& i : tinfo.inputs)
        if (i.kind == o.kind) ins.push_back(&i);
      if (ins.empty()) continue;  // a source may give several kinds; an error only when none fits
      any_fits = true;
      if (ins.size() > 1) {
        sink_.error(ref.where, "'" + ref.text() + "' gives " + std::string(to_string(o.kind)) + ", and stage '" + id + "' (" +
                                   tinfo.name + ") takes " + std::string(to_string(o.kind)) + " on " +
                                   std::to_string(ins.size()) + " inputs (" + names_of(ins) +
                                   "); name the port with the map form, e.g. 'inputs: {" + ins.front()->name + ": " +
                                   ref.text() + "}'");
        return;
      }
      auto slot = std::find_if(by_input.begin(), by_input.end(), [&](const auto& e) { return e.first == ins.front(); });
      if (slot == by_input.end()) by_input.push_back({ins.front(), {&o}});
      else slot->second.push_back(&o);
    }
    if (!any_fits) {
      sink_.error(ref.where, "stage '" + ref.text() + "' (" + sinfo.name + ") gives " + ports_text(outs) + ", but " +
                                 tinfo.name + " takes " + ports_text(tinfo.inputs));
      return;
    }
    for (const auto& [in, list] : by_input)
      if (list.size() > 1 && in->count != Multiplicity::many) {
        sink_.error(ref.where, "stage '" + ref.stage + "' (" + sinfo.name + ") gives " + std::to_string(list.size()) + " " +
                                   std::string(to_string(in->kind)) + " outputs (" + names_of(list) + "), but stage '" + id +
                                   "' (" + tinfo.name + ") takes one on input '" + in->name + "'; pick one with '" +
                                   ref.stage + "." + list.front()->name + "' or use the map form, e.g. 'inputs: {" +
                                   in->name + ": " + ref.stage + "." + list.front()->name + "}'");
        return;
      }
    for (const auto& [in, list] : by_input)
      for (const auto* o : list) add_route(target, ref, *o, *in, arriving);
  }

 private:
  DiagnosticSink& sink_;
};

}  // namespace

void route_inputs(std::vector<ValidatedStage>& stages, DiagnosticSink& sink) { InputRouter(sink).route(stages); }

}  // namespace kinelab::host
