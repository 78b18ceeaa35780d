// The schema of probabilistic studies (`kind: uq_study`): every key, its unit, bounds and meaning.
#pragma once

#include "io/input_schema.hpp"

namespace aspi::uq {

/// Sections "", "sampling", "inputs[]", "correlations[]", "interface_parameters[]" and its
/// "parameters[]", "fields[]", "limits" and "sensitivity" of a study; read_study takes its
/// allowed keys from here (the marginal's keys by `distribution`).
const io::InputSchema& uq_study_schema();

}  // namespace aspi::uq
