#pragma once
/// \file
/// Routing each stage's `inputs:` to its input ports, by port name (map form,
/// `stage.port`) or by kind where that is unambiguous (list form).

#include <vector>

#include "kinelab/host/config_error.hpp"
#include "kinelab/host/pipeline_validator.hpp"

namespace kinelab::host {

/// Fills ValidatedStage::routes of every stage with a plugin, in the order of its
/// `inputs:`, and reports into `sink`, each at its line and column: unknown stages and
/// self-inputs, unknown input ports and output ports (with "did you mean"), kind
/// mismatches, ambiguous list forms, `one` ports fed twice and required ports left empty.
void route_inputs(std::vector<ValidatedStage>& stages, DiagnosticSink& sink);

}  // namespace kinelab::host
