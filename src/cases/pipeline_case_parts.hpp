// Parts of the pipeline case reader, one file each: the pipe (pipeline_case_pipe.cpp) and the
// loads (pipeline_case_loads.cpp); soil zones and the whole case are in pipeline_case.cpp.
#pragma once

#include <vector>

#include "drivers/pullout_section_builder.hpp"
#include "io/input_node.hpp"
#include "pipeline/ground_movement.hpp"
#include "pipeline/load_stage.hpp"
#include "pipeline/pipeline_setup.hpp"

namespace aspi::cases {

/// The pipe as read: the beam's properties, its steel, and the section geometry an interface
/// spring needs.
struct PipeInput {
  pipeline::PipeProperties properties;
  drivers::PipeGeometry geometry;  // for the weight of an interface section
  /// `pipe.steel`: law (elastic when absent) and grade; E is the pipe's youngs_modulus.
  pipeline::SteelLaw steel;
  int fibres = 16;  ///< `pipe.steel.fibres`: fibres around the wall (-)
};

/// Reads `pipe:` (see read_pipeline_case for the checks), with `pipe.steel:`
///   law: elastic | bilinear | ramberg_osgood
///   yield_strength: 448 MPa        (stress at 0.5 % total strain; not for elastic)
///   ultimate_strength: 531 MPa     (not for elastic)
///   exponent: 15                   (ramberg_osgood: n, > 1)
///   uniform_strain: 0.05           (bilinear: total strain at the ultimate strength, 0.05)
///   fibres: 16                     (fibres around the wall, >= 8; 16 when absent)
PipeInput read_pipe(const io::InputNode& root);

/// Reads the root's `alignment:` (a list of at least two vertices, each `[x, y, z]` with units
/// or `{x: , y: , z: , bend_radius: }`; bend_radius only at interior vertices) and `geometry:
/// linear | nonlinear` (linear when absent) into `s`.
void read_alignment(const io::InputNode& root, pipeline::PipelineSetup& s);

/// The pipe length: `length:`, or the alignment's path length when `length:` is absent and an
/// alignment is given; both given must agree to 1 mm.
double read_pipe_length(const io::InputNode& root, const pipeline::Alignment& alignment);

/// Reads `loads.ground_movement` (none when absent), one pattern or a list of patterns that are
/// summed, for a pipe of length `length` (m).
pipeline::GroundMovement read_ground(const io::InputNode& loads, double length);

/// Reads `loads.stages` and then `loads.history` (generated cycles or a table, continuing from
/// the last stage's targets); a ground_factor needs a ground movement or a prescribed end
/// movement (`moves_ends`, which it scales too), and either needs a stage that applies it.
std::vector<pipeline::LoadStage> read_stages(const io::InputNode& loads,
                                             const pipeline::GroundMovement& ground,
                                             bool moves_ends = false);

/// Reads `petsc_options:` (a mapping of option names without '-' to values) into the setup.
void read_petsc_options(const io::InputNode& root, pipeline::PipelineSetup& s);

}  // namespace aspi::cases
