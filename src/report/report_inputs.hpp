// What a run keeps of its input for the report: a copy of the case file and the resolved inputs.
#pragma once

#include <nlohmann/json.hpp>

#include "cases/case_runner.hpp"
#include "io/run_directory.hpp"

namespace aspi::report {

/// The inputs of a prepared case as the run used them, in report units with the unit in each key
/// (`diameter_mm`): case identity, interface model (names, friction angles delta_peak and
/// delta_cs, c_int), soil, pipe, box, protocol, step and the derived setup (k_cns, K0).
nlohmann::json run_inputs_json(const cases::PreparedCase& prepared);

/// Writes DIR/case.yaml (the case file, byte for byte; "" when it was read from a string) and
/// DIR/inputs.json, so `aspi report DIR` needs neither the source tree nor the model files.
void write_run_inputs(const io::RunDirectory& directory, const cases::PreparedCase& prepared);

}  // namespace aspi::report
