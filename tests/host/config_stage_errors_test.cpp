// Config errors of one stage: unknown plugin, unknown / mistyped / out-of-range / bad-choice
// / missing parameters, and the plugin's own ParamError from create(), each at its line
// and column, exit status 2.
#include <gtest/gtest.h>

#include "config_error_check.hpp"

namespace {

using kinelab::test::host::expect_config_errors;

TEST(HostConfigStage, UnknownPluginWithDidYouMean) {
  expect_config_errors({.config = "kinelab: 1\n"
                                  "name: plugins\n"
                                  "stages:\n"
                                  "  - id: src\n"
                                  "    use: fixture.point3d\n",
                        .errors = {"{file}:5:10: error: unknown plugin 'fixture.point3d' (did you mean "
                                   "'fixture.points3d'?); 'kinelab plugins' lists the available plugins"}});
}

TEST(HostConfigStage, UnknownParameterWithDidYouMean) {
  expect_config_errors({.config = "kinelab: 1\n"
                                  "name: params\n"
                                  "stages:\n"
                                  "  - id: src\n"
                                  "    use: fixture.points3d\n"
                                  "    with:\n"
                                  "      framez: 3\n",
                        .errors = {"{file}:7:7: error: unknown parameter 'framez' for plugin fixture.points3d (did you "
                                   "mean 'frames'?); it takes: frames, fps, landmarks, file, address_artifact"}});
}

TEST(HostConfigStage, ParameterOfTheWrongType) {
  expect_config_errors(
      {.config = "kinelab: 1\n"
                 "name: params\n"
                 "stages:\n"
                 "  - id: src\n"
                 "    use: fixture.points3d\n"
                 "    with:\n"
                 "      frames: 2.5\n"
                 "      fps: fast\n"
                 "      landmarks: [hip, 3]\n",
       .errors = {"{file}:7:15: error: parameter 'frames' of fixture.points3d: expected an integer, got number 2.5",
                  "{file}:8:12: error: parameter 'fps' of fixture.points3d: expected a number, got string fast",
                  "{file}:9:18: error: parameter 'landmarks' of fixture.points3d: item 1: expected a string, got "
                  "integer 3"}});
}

TEST(HostConfigStage, QuotedNumberIsAString) {
  expect_config_errors({.config = "kinelab: 1\n"
                                  "name: params\n"
                                  "stages:\n"
                                  "  - {id: src, use: fixture.points3d, with: {frames: \"3\"}}\n",
                        .errors = {"{file}:4:53: error: parameter 'frames' of fixture.points3d: expected an integer, got "
                                   "string 3"}});
}

TEST(HostConfigStage, ParameterOutOfRange) {
  expect_config_errors({.config = "kinelab: 1\n"
                                  "name: params\n"
                                  "stages:\n"
                                  "  - id: src\n"
                                  "    use: fixture.points3d\n"
                                  "    with: {frames: 0, fps: 20000}\n",
                        .errors = {"{file}:6:20: error: parameter 'frames' of fixture.points3d: value 0 is out of range "
                                   "[1, 100000] frames",
                                   "{file}:6:28: error: parameter 'fps' of fixture.points3d: value 20000 is out of range "
                                   "[1, 10000] Hz"}});
}

TEST(HostConfigStage, BadChoice) {
  expect_config_errors({.config = "kinelab: 1\n"
                                  "name: params\n"
                                  "stages:\n"
                                  "  - {id: src, use: fixture.points3d}\n"
                                  "  - id: m\n"
                                  "    use: fixture.metric\n"
                                  "    inputs: [src]\n"
                                  "    with:\n"
                                  "      landmark: hip\n"
                                  "      axis: w\n",
                        .errors = {"{file}:10:13: error: parameter 'axis' of fixture.metric: 'w' is not one of: x, y, z"}});
}

TEST(HostConfigStage, MissingRequiredParameter) {
  // Without `with:` the error points at the stage; with one, at the `with:` map.
  expect_config_errors({.config = "kinelab: 1\n"
                                  "name: params\n"
                                  "stages:\n"
                                  "  - {id: src, use: fixture.points3d}\n"
                                  "  - id: m\n"
                                  "    use: fixture.metric\n"
                                  "    inputs: [src]\n"
                                  "  - id: m2\n"
                                  "    use: fixture.metric\n"
                                  "    inputs: [src]\n"
                                  "    with: {axis: y}\n",
                        .errors = {"{file}:5:5: error: stage 'm' (fixture.metric) is missing required parameter "
                                   "'landmark' (string, required): Landmark to follow",
                                   "{file}:11:11: error: stage 'm2' (fixture.metric) is missing required parameter "
                                   "'landmark' (string, required): Landmark to follow"}});
}

TEST(HostConfigStage, ParamErrorFromCreateIsReportedAtTheParameter) {
  expect_config_errors({.config = "kinelab: 1\n"
                                  "name: picky\n"
                                  "stages:\n"
                                  "  - id: p\n"
                                  "    use: fixture.picky\n"
                                  "    with:\n"
                                  "      low: 2\n"
                                  "      high: 1.5\n",
                        .errors = {"{file}:8:7: error: parameter 'high' of stage 'p' (fixture.picky): high (1.5 m) must "
                                   "be greater than low (2 m)"}});
}

TEST(HostConfigStage, ParamErrorForADefaultedParameterPointsAtTheStage) {
  // `high` keeps its default 1; `low: 5` makes it invalid: no line holds `high`, so the
  // error points at the stage's `with:` map.
  expect_config_errors({.config = "kinelab: 1\n"
                                  "name: picky\n"
                                  "stages:\n"
                                  "  - id: p\n"
                                  "    use: fixture.picky\n"
                                  "    with:\n"
                                  "      low: 5\n",
                        .errors = {"{file}:7:7: error: parameter 'high' of stage 'p' (fixture.picky): high (1 m) must "
                                   "be greater than low (5 m)"}});
}

TEST(HostConfigStage, ParamErrorAboutTheBodyModel) {
  expect_config_errors({.config = "kinelab: 1\n"
                                  "name: model\n"
                                  "model: tiny.yaml\n"
                                  "stages:\n"
                                  "  - {id: src, use: fixture.points3d}\n"
                                  "  - id: m\n"
                                  "    use: fixture.metric\n"
                                  "    inputs: [src]\n"
                                  "    with: {landmark: toe}\n",
                        .errors = {"{file}:9:12: error: parameter 'landmark' of stage 'm' (fixture.metric): landmark "
                                   "'toe' is not in body model 'tiny'"},
                        .extra_files = {{"tiny.yaml", "name: tiny\nlandmarks: [hip, knee, ankle]\n"}}});
}

TEST(HostConfigStage, EveryProblemIsReportedInOneRun) {
  expect_config_errors(
      {.config = "kinelab: 1\n"
                 "name: many\n"
                 "stages:\n"
                 "  - {id: src, use: fixture.points3d, with: {frames: -1}}\n"
                 "  - {id: p, use: fixture.passthrough, inputs: [src], with: {adress_artifact: true}}\n"
                 "  - {id: x, use: vendor.blackbox}\n",
       .errors = {"{file}:4:53: error: parameter 'frames' of fixture.points3d: value -1 is out of range [1, 100000] frames",
                  "{file}:5:61: error: unknown parameter 'adress_artifact' for plugin fixture.passthrough (did you mean "
                  "'address_artifact'?); it takes: address_artifact",
                  "{file}:6:18: error: unknown plugin 'vendor.blackbox'; 'kinelab "
                  "plugins' lists the available plugins"}});
}

}  // namespace
