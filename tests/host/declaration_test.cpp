// check_declaration: what makes a plugin's own declaration invalid (the host refuses it).
#include <gtest/gtest.h>

#include "kinelab/host/plugin_registry.hpp"

namespace {

using kinelab::DataKind;
using kinelab::Multiplicity;
using kinelab::ParamSpec;
using kinelab::PluginInfo;
using kinelab::PluginKind;

PluginInfo valid() {
  return PluginInfo{.name = "family.name",
                    .kind = PluginKind::metric,
                    .version = "1.0.0",
                    .summary = "s",
                    .doc = "",
                    .inputs = {{"points", DataKind::points3d, Multiplicity::one, "p"}},
                    .outputs = {{"series", DataKind::series, Multiplicity::one, "s"}},
                    .params = {ParamSpec::integer("n", "n").range(1, 5).def(2)},
                    .needs_model = false};
}

TEST(HostDeclaration, ValidDeclarationHasNoProblems) { EXPECT_TRUE(kinelab::host::check_declaration(valid()).empty()); }

TEST(HostDeclaration, EachProblemIsNamed) {
  using V = std::vector<std::string>;
  auto problems = [](auto change) {
    PluginInfo info = valid();
    change(info);
    return kinelab::host::check_declaration(info);
  };
  EXPECT_EQ(problems([](PluginInfo& i) { i.name = "NoFamily"; }), V{"name 'NoFamily' must be 'family.name' in lower case"});
  EXPECT_EQ(problems([](PluginInfo& i) { i.kind = PluginKind::invalid; }), V{"kind is not set"});
  EXPECT_EQ(problems([](PluginInfo& i) { i.version.clear(); }), V{"version is empty"});
  EXPECT_EQ(problems([](PluginInfo& i) { i.summary.clear(); }), V{"summary is empty"});
  EXPECT_EQ(problems([](PluginInfo& i) { i.params[0].def("three"); }),
            V{"default of 'n': expected an integer, got string three"});
  EXPECT_EQ(problems([](PluginInfo& i) { i.params[0].def(9); }), V{"default of 'n': value 9 is out of range [1, 5]"});
  EXPECT_EQ(problems([](PluginInfo& i) { i.params[0].required(); }), V{"parameter 'n' is required and has a default"});
  EXPECT_EQ(problems([](PluginInfo& i) { i.params.push_back(i.params[0]); }), V{"parameter 'n' declared twice"});
  EXPECT_EQ(problems([](PluginInfo& i) { i.params[0].doc.clear(); }), V{"parameter 'n' has no doc"});
  EXPECT_EQ(problems([](PluginInfo& i) { i.params.push_back(ParamSpec::choice("c", "c", {})); }),
            V{"choice parameter 'c' lists no choices"});
  EXPECT_EQ(problems([](PluginInfo& i) { i.inputs[0].kind = DataKind::invalid; }), V{"input port 'points' has no data kind"});
  EXPECT_EQ(problems([](PluginInfo& i) { i.outputs.push_back(i.outputs[0]); }), V{"output port 'series' declared twice"});
  EXPECT_EQ(problems([](PluginInfo& i) { i.outputs[0].count = Multiplicity::invalid; }),
            V{"output port 'series' has no multiplicity"});
}

}  // namespace
