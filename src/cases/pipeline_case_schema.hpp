// The schema of pipeline case files (`kind: pipeline`): every key, its unit and meaning.
#pragma once

#include "io/input_schema.hpp"

namespace aspi::cases {

/// Sections of a pipeline case: "", "pipe", "pipe.steel", "alignment[]", "ends",
/// "soil_zones[]" and its "axial", "lateral", "vertical", "loads", "loads.ground_movement",
/// "loads.stages[]", "loads.history" with "cycles" and "table", "output", "strain_limits".
/// read_pipeline_case and its parts take their allowed keys and choices from here.
const io::InputSchema& pipeline_case_schema();

}  // namespace aspi::cases
