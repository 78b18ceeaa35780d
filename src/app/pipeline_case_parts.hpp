// Parts of the pipeline case reader, one file each: the pipe (pipeline_case_pipe.cpp) and the
// loads (pipeline_case_loads.cpp); soil zones and the whole case are in pipeline_case.cpp.
#pragma once

#include <vector>

#include "drivers/pullout_section_builder.hpp"
#include "io/input_node.hpp"
#include "pipeline/ground_movement.hpp"
#include "pipeline/load_stage.hpp"
#include "pipeline/pipeline_setup.hpp"

namespace aspi::app {

/// The pipe as read: the beam's properties and the section geometry an interface spring needs.
struct PipeInput {
  pipeline::PipeProperties properties;
  drivers::PipeGeometry geometry;  // for the weight of an interface section
};

/// Reads `pipe:` (see read_pipeline_case for the checks).
PipeInput read_pipe(const io::InputNode& root);

/// Reads `loads.ground_movement` (none when absent) for a pipe of length `length` (m).
pipeline::GroundMovement read_ground(const io::InputNode& loads, double length);

/// Reads `loads.stages`; a ground_factor needs a ground movement, and a ground movement needs a
/// stage that applies it.
std::vector<pipeline::LoadStage> read_stages(const io::InputNode& loads,
                                             const pipeline::GroundMovement& ground);

}  // namespace aspi::app
