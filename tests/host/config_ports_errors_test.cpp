// Config errors of named input ports (`inputs: {port: stage}` and `stage.port`): an unknown
// input port, an unknown output port, a kind mismatch, an ambiguous list form, a `one` port
// fed twice and a required port left empty, each at its line and column, exit status 2.
// fixture.two_trials takes Points3D on `points` and on `reference`; fixture.pair gives
// Points3D on `first` and on `second`.
#include <gtest/gtest.h>

#include "config_error_check.hpp"
#include "host_test_helpers.hpp"

namespace {

using kinelab::test::host::expect_config_errors;

const std::string kHead =
    "kinelab: 1\n"
    "name: ports\n"
    "stages:\n"
    "  - {id: dyn, use: fixture.points3d}\n"
    "  - {id: still, use: fixture.points3d}\n";

const std::string kNeedsPoints =
    "{file}:7:10: error: stage 'cmp' (fixture.two_trials) needs input 'points' (Points3D: the dynamic trial); name a "
    "stage for it in the map form, e.g. 'inputs: {points: STAGE}'";
const std::string kNeedsReference =
    "{file}:7:10: error: stage 'cmp' (fixture.two_trials) needs input 'reference' (Points3D: the static trial); name a "
    "stage for it in the map form, e.g. 'inputs: {reference: STAGE}'";

TEST(HostConfigPorts, UnknownInputPortWithSuggestion) {
  expect_config_errors({.config = kHead +
                                  "  - id: cmp\n"
                                  "    use: fixture.two_trials\n"
                                  "    inputs: {points: dyn, refrence: still}\n",
                        .errors = {kNeedsReference,
                                   "{file}:8:27: error: unknown input port 'refrence' of stage 'cmp' (fixture.two_trials) "
                                   "(did you mean 'reference'?); it takes points (Points3D), reference (Points3D)"}});
}

TEST(HostConfigPorts, UnknownInputPortInABlockMap) {
  expect_config_errors({.config = kHead +
                                  "  - id: cmp\n"
                                  "    use: fixture.two_trials\n"
                                  "    inputs:\n"
                                  "      points: dyn\n"
                                  "      frobnicate: still\n",
                        .errors = {kNeedsReference,
                                   "{file}:10:7: error: unknown input port 'frobnicate' of stage 'cmp' (fixture.two_trials); "
                                   "it takes points (Points3D), reference (Points3D)"}});
}

TEST(HostConfigPorts, UnknownOutputPortWithSuggestion) {
  expect_config_errors({.config = "kinelab: 1\n"
                                  "name: ports\n"
                                  "stages:\n"
                                  "  - {id: pair, use: fixture.pair}\n"
                                  "  - {id: still, use: fixture.points3d}\n"
                                  "  - id: cmp\n"
                                  "    use: fixture.two_trials\n"
                                  "    inputs: {points: pair.frist, reference: still}\n",
                        .errors = {kNeedsPoints,
                                   "{file}:8:22: error: stage 'pair' (fixture.pair) has no output port 'frist' (did you mean "
                                   "'first'?); it gives first (Points3D), second (Points3D)"}});
}

TEST(HostConfigPorts, UnknownOutputPortInTheListForm) {
  expect_config_errors({.config = "kinelab: 1\n"
                                  "name: ports\n"
                                  "stages:\n"
                                  "  - {id: pair, use: fixture.pair}\n"
                                  "  - {id: p, use: fixture.passthrough, inputs: [pair.secnod]}\n",
                        .errors = {"{file}:5:18: error: stage 'p' (fixture.passthrough) needs input 'points' (Points3D: "
                                   "3D landmarks); list a stage that gives Points3D in its inputs",
                                   "{file}:5:48: error: stage 'pair' (fixture.pair) has no output port 'secnod' (did you "
                                   "mean 'second'?); it gives first (Points3D), second (Points3D)"}});
}

TEST(HostConfigPorts, KindMismatchOnANamedPort) {
  expect_config_errors({.config = kHead +
                                  "  - {id: cam, use: fixture.points2d}\n"
                                  "  - id: cmp\n"
                                  "    use: fixture.two_trials\n"
                                  "    inputs: {points: cam, reference: still}\n",
                        .errors = {"{file}:8:10: error: stage 'cmp' (fixture.two_trials) needs input 'points' (Points3D: "
                                   "the dynamic trial); name a stage for it in the map form, e.g. 'inputs: {points: STAGE}'",
                                   "{file}:9:22: error: input 'points' of stage 'cmp' (fixture.two_trials) takes Points3D, "
                                   "but 'cam' (fixture.points2d) gives points (Points2D)"}});
}

TEST(HostConfigPorts, ListFormIsAmbiguousWithTwoPortsOfTheKind) {
  expect_config_errors({.config = kHead +
                                  "  - id: cmp\n"
                                  "    use: fixture.two_trials\n"
                                  "    inputs: [dyn, still]\n",
                        .errors = {kNeedsPoints, kNeedsReference,
                                   "{file}:8:14: error: 'dyn' gives Points3D, and stage 'cmp' (fixture.two_trials) takes "
                                   "Points3D on 2 inputs (points, reference); name the port with the map form, e.g. "
                                   "'inputs: {points: dyn}'",
                                   "{file}:8:19: error: 'still' gives Points3D, and stage 'cmp' (fixture.two_trials) takes "
                                   "Points3D on 2 inputs (points, reference); name the port with the map form, e.g. "
                                   "'inputs: {points: still}'"}});
}

TEST(HostConfigPorts, ListFormIsAmbiguousWithASourceOfTwoOutputsOfTheKind) {
  expect_config_errors({.config = "kinelab: 1\n"
                                  "name: ports\n"
                                  "stages:\n"
                                  "  - {id: pair, use: fixture.pair}\n"
                                  "  - id: p\n"
                                  "    use: fixture.passthrough\n"
                                  "    inputs: [pair]\n",
                        .errors = {"{file}:6:10: error: stage 'p' (fixture.passthrough) needs input 'points' (Points3D: "
                                   "3D landmarks); list a stage that gives Points3D in its inputs",
                                   "{file}:7:14: error: stage 'pair' (fixture.pair) gives 2 Points3D outputs (first, "
                                   "second), but stage 'p' (fixture.passthrough) takes one on input 'points'; pick one "
                                   "with 'pair.first' or use the map form, e.g. 'inputs: {points: pair.first}'"}});
}

TEST(HostConfigPorts, MapFormNamingASourceOfTwoOutputsOfTheKind) {
  expect_config_errors({.config = "kinelab: 1\n"
                                  "name: ports\n"
                                  "stages:\n"
                                  "  - {id: pair, use: fixture.pair}\n"
                                  "  - id: cmp\n"
                                  "    use: fixture.two_trials\n"
                                  "    inputs: {points: pair, reference: pair.first}\n",
                        .errors = {"{file}:6:10: error: stage 'cmp' (fixture.two_trials) needs input 'points' (Points3D: "
                                   "the dynamic trial); name a stage for it in the map form, e.g. 'inputs: {points: STAGE}'",
                                   "{file}:7:22: error: stage 'pair' (fixture.pair) gives 2 Points3D outputs (first, "
                                   "second), but input 'points' of 'cmp' takes one; pick one, e.g. 'pair.first'"}});
}

TEST(HostConfigPorts, OnePortFedTwice) {
  expect_config_errors({.config = kHead +
                                  "  - id: cmp\n"
                                  "    use: fixture.two_trials\n"
                                  "    inputs: {points: [dyn, still], reference: still}\n",
                        .errors = {"{file}:7:10: error: stage 'cmp' (fixture.two_trials) takes one Points3D on input "
                                   "'points', but its inputs give more than one"}});
}

TEST(HostConfigPorts, RequiredPortLeftEmpty) {
  expect_config_errors({.config = kHead +
                                  "  - id: cmp\n"
                                  "    use: fixture.two_trials\n"
                                  "    inputs: {points: dyn}\n",
                        .errors = {kNeedsReference}});
}

TEST(HostConfigPorts, MalformedReferences) {
  expect_config_errors({.config = kHead +
                                  "  - id: cmp\n"
                                  "    use: fixture.two_trials\n"
                                  "    inputs: {points: dyn., reference: [], other: 3}\n",
                        .errors = {kNeedsPoints, kNeedsReference,
                                   "{file}:8:22: error: 'dyn.' is not a stage input: write a stage id or STAGE.PORT, e.g. "
                                   "'filter.points'",
                                   "{file}:8:39: error: input port 'reference' lists no stage",
                                   "{file}:8:50: error: 'inputs' entries must be stage ids or STAGE.PORT, got 3"}});
}

TEST(HostConfigPorts, InputsOfTheWrongType) {
  expect_config_errors({.config = kHead +
                                  "  - id: cmp\n"
                                  "    use: fixture.two_trials\n"
                                  "    inputs: 3\n",
                        .errors = {kNeedsPoints, kNeedsReference,
                                   "{file}:8:13: error: 'inputs' must be a list of stages ([a, b.port]) or a map of input "
                                   "ports ({points: a, reference: b.port}), got 3"}});
}

}  // namespace
