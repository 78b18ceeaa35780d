// Reads a `kind: pipeline` case file into a checked pipeline::PipelineSetup (docs/theory.md
// sections 5-7).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cases/pipeline_case_outputs.hpp"
#include "io/input_node.hpp"
#include "pipeline/pipeline_setup.hpp"

namespace aspi::cases {

/// One soil zone as read, kept for the summary and the log (SI).
struct PipelineSoilZone {
  double from = 0.0;         ///< chainage where the zone starts (m); it ends at the next zone
  double cover = 0.0;        ///< H, depth of the pipe centreline below the surface (m)
  double unit_weight = 0.0;  ///< gamma, effective unit weight of the cover (N/m^3)
  /// "ala_bilinear", "tz_simple1", "linear", "interface" (axial); "ala_bilinear",
  /// "ala_hyperbolic", "linear" (lateral, vertical)
  std::string axial_law, lateral_law, vertical_law;
  double axial_capacity = 0.0;  ///< T_u of an ala_bilinear zone, t_ult of tz_simple1 (N/m), else 0
  std::string interface_model;  ///< name of the interface model ("" unless interface)
};

/// A pipeline case, read and checked: nothing left that can fail on input.
struct PipelineCase {
  std::filesystem::path file;  ///< the case file
  std::string text;  ///< its text as the reader parsed it: written as case.yaml, in the digest
  /// The files it included (interface models and their soils), each as its path and text, in
  /// the order read: part of the checkpoint digest too.
  std::string included_text;
  std::string name;  ///< file stem
  std::string title;
  double element_size = 0.0;  ///< requested element size (m); the mesh uses length/elements
  pipeline::PipelineSetup setup;
  std::vector<PipelineSoilZone> zones;
  PipelineOutputOptions outputs;  ///< output schedules, strain limits, cyclic criterion
};

/// True when the YAML file at `file` is a mapping whose `kind:` is `pipeline`. A file that
/// cannot be read or parsed gives false, so the ordinary case reader reports its error.
bool is_pipeline_case_file(const std::filesystem::path& file);

/// Reads a pipeline case from its root mapping. Checks (each a core::InputError at the key, with
/// file, line and column): unknown keys at every level, units, and
/// - pipe: 0 < diameter <= 10 m, 0 < wall_thickness < diameter/2, youngs_modulus > 0,
///   poisson_ratio in [0, 0.5), thermal_expansion >= 0, density > 0, contents_weight >= 0;
/// - length > 0, 0 < element_size <= length, at most 10^6 elements;
/// - ends: `start` and `end` each `free`, `anchored` or a mapping of dofs (ux uy uz rx ry rz) to
///   `fixed`, `free` or a prescribed movement at ground factor 1 (|ux..uz| <= 100 m, |rx..rz| <=
///   1 rad, global axes), scaled by the stages' ground_factor; some stage must apply it;
/// - soil_zones: a non-empty list, the first `from: 0 m`, strictly increasing and < length;
///   cover > 0 and unit_weight > 0; axial law `ala_bilinear` (friction_angle or
///   undrained_strength, coating, slip_displacement > 0, optional K0), `tz_simple1` (type 1 or
///   2, z50 > 0, and t_ult > 0 or the ALA coating and optional K0 that give T_u), `linear`
///   (stiffness > 0) or `interface` (model file, optional suction >= 0); lateral and vertical
///   `ala_bilinear`, `ala_hyperbolic` (r = z/(A + B z), A = 0.15 z_u/P_u, B = 0.85/P_u, capped
///   at P_u, Masing unloading; vertical: uplift and bearing backbones) or `linear`;
/// - loads: `stages` (each with steps >= 1 and at least one of temperature_change, pressure >= 0,
///   ground_factor) and/or a `history` run after them: `cycles: {count >= 1, temperature_low
///   (default 0 K), temperature_high > temperature_low, pressure or pressure_low/pressure_high,
///   steps_heat, steps_cool >= 1, steps_hold >= 0}` or `table: {rows: [[label,
///   temperature_change, pressure], ...] or file: CSV (header line, then `label, 60 K, 10 MPa`
///   per line), steps >= 1 per row}`;
/// - loads.ground_movement: one pattern or a list (summed), each with `type:`
///   `longitudinal_block`, `longitudinal_ramp`, `longitudinal_sinusoidal` (start, length > 0,
///   displacement; shape one_minus_cosine or half_sine), `transverse_block`,
///   `transverse_distributed` (start, width > 0, direction lateral or vertical, displacement),
///   `transverse_step` (chainage, direction, displacement), `fault_crossing` (chainage, offset,
///   crossing_angle in (0, 180) deg, width > 0, optional vertical_offset; the zone inside the
///   pipe) or `table` (direction, chainage list, load_factor list, one displacement row per
///   load factor); every zone inside the pipe, and some stage must apply the movement.
/// Interface models are read (and calibrated) by cases::read_interface_model.
PipelineCase read_pipeline_case(const io::InputNode& root);

/// Loads and reads a pipeline case file.
PipelineCase read_pipeline_case_file(const std::filesystem::path& file);

/// core::InputError at `root`'s element_size when the case `c` read from it needs more than
/// `machine_bytes` of memory. read_pipeline_case checks against the machine's physical memory;
/// the need is measured per element (pipeline_case.cpp).
void check_pipeline_memory(const io::InputNode& root, const PipelineCase& c, double machine_bytes);

}  // namespace aspi::cases
