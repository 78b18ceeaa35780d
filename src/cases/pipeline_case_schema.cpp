// The schema of pipeline case files: the keys read_pipeline_case and its parts accept, with units
// and meanings (ALA 2001 Appendix B, docs/theory.md section 5, for the ALA springs; section 3 for
// the interface law).
#include "cases/pipeline_case_schema.hpp"

#include "cases/pipe_schema_rows.hpp"
#include "cases/pipeline_case_outputs.hpp"

namespace aspi::cases {

namespace {

using V = std::vector<std::string>;

const V kCoatings = {
    "concrete", "coal_tar", "rough_steel", "smooth_steel", "fusion_bonded_epoxy", "polyethylene"};

io::InputSection transverse(const std::string& key, const std::string& what) {
  return io::InputSection(
      "soil_zones[]." + key, "law",
      {
          {"law",
           "",
           "required",
           what + ": ALA 2001 bilinear or hyperbolic from the zone's soil, or linear",
           {"ala_bilinear", "ala_hyperbolic", "linear"}},
          {"stiffness",
           "pressure",
           "required",
           "spring stiffness per pipe length (kN/m per m)",
           {},
           {"linear"},
           "in (0, 1e10 kPa]"},
      });
}

io::InputSchema build() {
  using io::InputSection;
  const V ground_all = {
      "longitudinal_block",     "longitudinal_ramp", "longitudinal_sinusoidal", "transverse_block",
      "transverse_distributed", "transverse_step",   "fault_crossing",          "table"};
  std::vector<InputSection> s;
  s.push_back(InputSection(
      "", "",
      {
          {"kind", "", "required", "a pipeline case", {"pipeline"}},
          {"title", "text", "required", "one line shown in outputs and reports"},
          {"notes", "text", "none", "free text"},
          {"pipe", "mapping", "required", "the pipe (`pipe.*`)"},
          {"length",
           "length",
           "the alignment's",
           "pipe length; with an alignment it must match its path length",
           {},
           {},
           "in (0, 10000 km]"},
          {"element_size", "length", "required", "beam element length (at most 1e6 elements)"},
          {"alignment", "list", "straight",
           "vertices `[x, y, z]` with units, or mappings (`alignment[].*`), at least 2"},
          {"geometry",
           "",
           "linear",
           "nonlinear: moderate rotations (membrane tension); corotational: large "
           "displacements and rotations (rotation dofs are rotation vectors)",
           {"linear", "nonlinear", "corotational"}},
          {"ends", "mapping", "both free", "end conditions (`ends.*`)"},
          {"soil_zones", "list", "required",
           "soil zones by chainage (`soil_zones[].*`), the first `from: 0 m`"},
          {"loads", "mapping", "required", "stages, ground movement, history (`loads.*`)"},
          {"output", "mapping", "defaults below", "output schedules (`output.*`)"},
          {"strain_limits", "mapping", "none", "strain checks (`strain_limits.*`)"},
          {"petsc_options", "mapping", "none",
           "PETSc options without the '-' and their values, e.g. `{snes_rtol: 1e-8}`; the "
           "command line and PETSC_OPTIONS override them"},
      }));
  s.push_back(InputSection(
      "pipe", "",
      {
          pipe_rows::diameter(),
          pipe_rows::wall_thickness(),
          {"youngs_modulus", "pressure", "required", "E of the steel", {}, {}, "in (0, 10000 GPa]"},
          {"poisson_ratio", "number", "required", "nu", {}, {}, "in [0, 0.5)"},
          {"thermal_expansion",
           "1/temperature",
           "required",
           "alpha, e.g. `11.7e-6 1/K`",
           {},
           {},
           "in [0, 1e-3 1/K]"},
          pipe_rows::density(),
          pipe_rows::contents_weight(),
          {"steel", "mapping", "elastic", "the steel law (`pipe.steel.*`)"},
      }));
  const V plastic = {"bilinear", "ramberg_osgood"};
  s.push_back(InputSection(
      "pipe.steel", "law",
      {
          {"law",
           "",
           "required",
           "elastic, bilinear or Ramberg-Osgood fibres",
           {"elastic", "bilinear", "ramberg_osgood"}},
          {"yield_strength",
           "pressure",
           "required",
           "stress at 0.5 % total strain, < 0.005 E",
           {},
           plastic},
          {"ultimate_strength", "pressure", "required", ">= yield_strength", {}, plastic},
          {"uniform_strain",
           "number",
           "0.05",
           "total strain at the ultimate strength (m/m), above the yield strain",
           {},
           {"bilinear"}},
          {"exponent",
           "number",
           "required",
           "Ramberg-Osgood n",
           {},
           {"ramberg_osgood"},
           "in (1, 1000]"},
          {"fibres", "integer", "16", "fibres around the wall", {}, plastic, "in [8, 256]"},
      }));
  s.push_back(InputSection(
      "alignment[]", "",
      {
          {"x", "length", "required", "vertex position x (a vertex may also be `[x, y, z]`)"},
          {"y", "length", "required", "vertex position y"},
          {"z", "length", "required", "vertex position z, up +"},
          {"bend_radius",
           "length",
           "none",
           "bend radius at an interior vertex",
           {},
           {"interior"},
           ">= 0"},
      }));
  s.push_back(InputSection(
      "ends", "",
      {
          {"start", "`free`, `anchored` or a mapping", "free (torsion held)",
           "the end at chainage 0: free, all six dofs held, or per dof (`ends.start.*`)"},
          {"end", "`free`, `anchored` or a mapping", "free",
           "the end at the pipe's length: as start (`ends.end.*`)"},
      }));
  for (const char* end : {"start", "end"}) {
    std::vector<io::InputKey> dofs;
    for (const char* u : {"ux", "uy", "uz"})
      dofs.push_back({u,
                      "length, `fixed` or `free`",
                      "the end's default",
                      std::string("held, free, or a prescribed movement along global ") + u[1] +
                          " at ground factor 1 (scaled by the stages' ground_factor)",
                      {},
                      {},
                      "in [-100 m, 100 m]"});
    for (const char* r : {"rx", "ry", "rz"})
      dofs.push_back({r,
                      "angle, `fixed` or `free`",
                      "the end's default",
                      std::string("held, free, or a prescribed rotation about global ") + r[1] +
                          " at ground factor 1",
                      {},
                      {},
                      "in [-1, 1] rad"});
    s.push_back(InputSection(std::string("ends.") + end, "", std::move(dofs)));
  }
  s.push_back(InputSection(
      "soil_zones[]", "",
      {
          {"from", "length", "required",
           "chainage where the zone starts, increasing; the first 0 m"},
          {"cover",
           "length",
           "required",
           "cover H to the pipe centreline",
           {},
           {},
           "in (0, 1000 m]"},
          {"unit_weight",
           "unit weight",
           "required",
           "soil unit weight gamma",
           {},
           {},
           "in (0, 100 kN/m^3]"},
          // The range of the ALA 2001 transverse charts.
          {"friction_angle", "angle", "none", "phi' for the ALA springs", {}, {}, "in [0, 45] deg"},
          // ALA 2001's adhesion factor alpha(c_u) reaches 0 near 234 kPa.
          {"undrained_strength",
           "pressure",
           "none",
           "c_u for the ALA springs",
           {},
           {},
           "in [0, 230] kPa"},
          {"axial", "mapping", "required", "the axial spring (`soil_zones[].axial.*`)"},
          {"lateral", "mapping", "required", "the lateral spring"},
          {"vertical", "mapping", "required", "the vertical spring (uplift and bearing)"},
          {"notes", "text", "none", "free text"},
      },
      "the ALA laws need the zone's friction_angle or undrained_strength."));
  const V ala = {"ala_bilinear", "tz_simple1"};
  s.push_back(InputSection(
      "soil_zones[].axial", "law",
      {
          {"law",
           "",
           "required",
           "ALA 2001 bilinear, TzSimple1, linear, or the CNS interface model (hybrid section)",
           {"ala_bilinear", "tz_simple1", "linear", "interface"}},
          {"stiffness",
           "pressure",
           "required",
           "spring stiffness per pipe length (kN/m per m)",
           {},
           {"linear"},
           "in (0, 1e10 kPa]"},
          {"coating", "", "required for ala_bilinear",
           "ALA 2001 coating class that sets T_u (tz_simple1: instead of t_ult)", kCoatings, ala},
          {"K0",
           "number",
           "1 - sin phi",
           "at-rest coefficient of the ALA T_u",
           {},
           ala,
           "in (0, 5]"},
          {"slip_displacement",
           "length",
           "required",
           "displacement at which T_u is reached",
           {},
           {"ala_bilinear"},
           "in (0, 1 m]"},
          {"type",
           "integer",
           "required",
           "1 (Reese and O'Neill 1987) or 2 (Mosher 1984)",
           {},
           {"tz_simple1"},
           "in [1, 2]"},
          {"t_ult",
           "force/length",
           "the ALA T_u",
           "ultimate axial resistance; not with coating or K0",
           {},
           {"tz_simple1"},
           "in (0, 1e6 kN/m]"},
          {"z50",
           "length",
           "required",
           "displacement at half of t_ult",
           {},
           {"tz_simple1"},
           "in (0, 1 m]"},
          {"model",
           "path or mapping",
           "required",
           "interface model file, or the model inline",
           {},
           {"interface"}},
          {"suction",
           "pressure",
           "0 kPa",
           "matric suction of the zone",
           {},
           {"interface"},
           "in [0, 100 MPa]"},
          {"min_substep",
           "length",
           "0.01 mm",
           "first slip substep after each converged step, and the shortest",
           {},
           {"interface"},
           "in [0.0001 mm, 10 mm]"},
          {"max_substep",
           "length",
           "2 mm",
           "longest slip substep, >= min_substep",
           {},
           {"interface"},
           "in [0.01 mm, 100 mm]"},
          {"substep_tolerance",
           "number",
           "2e-3",
           "local error per substep relative to the vertical soil pressure at the pipe",
           {},
           {"interface"},
           "in (0, 0.1]"},
      }));
  s.push_back(transverse("lateral", "horizontal, across the pipe"));
  s.push_back(transverse("vertical", "uplift above, bearing below"));
  s.push_back(InputSection(
      "loads", "",
      {
          {"stages", "list", "none", "load stages, run first (`loads.stages[].*`)"},
          {"ground_movement", "mapping or list", "none",
           "a ground-movement pattern, or a list of them that are summed"},
          {"history", "mapping", "none", "a temperature and pressure history after the stages"},
      },
      "give stages, a history, or both; a ground movement needs a stage with a ground_factor."));
  const V longitudinal = {"longitudinal_block", "longitudinal_ramp", "longitudinal_sinusoidal"};
  const V zoned = {"longitudinal_block", "longitudinal_ramp", "longitudinal_sinusoidal",
                   "transverse_block", "transverse_distributed"};
  const V shaped = {"longitudinal_sinusoidal", "transverse_distributed"};
  const V directed = {"transverse_block", "transverse_distributed", "transverse_step", "table"};
  s.push_back(InputSection(
      "loads.ground_movement", "type",
      {
          {"type", "", "required",
           "block: uniform; ramp: 0 rising to the displacement at the toe; sinusoidal and "
           "distributed: a bell (shape); step: -d/2 before, +d/2 after; fault; table",
           ground_all},
          {"start", "length", "required", "chainage where the moving zone starts", {}, zoned},
          {"length",
           "length",
           "required",
           "length of the moving zone along the pipe",
           {},
           longitudinal},
          {"width",
           "length",
           "required",
           "width of the moving zone (transverse), or over which the fault offset is spread",
           {},
           {"transverse_block", "transverse_distributed", "fault_crossing"}},
          {"direction",
           "",
           "required",
           "component of the movement; axial only for a table",
           {"axial", "lateral", "vertical"},
           directed},
          {"displacement",
           "length (table: list of lists)",
           "required",
           "ground displacement (not 0, axial + along the chainage, vertical + up); a table: one "
           "row per load factor, one value per chainage",
           {},
           {"longitudinal_block", "longitudinal_ramp", "longitudinal_sinusoidal",
            "transverse_block", "transverse_distributed", "transverse_step", "table"},
           "in [-100 m, 100 m]"},
          {"shape",
           "",
           "one_minus_cosine",
           "the bell of the zone",
           {"one_minus_cosine", "half_sine"},
           shaped},
          {"chainage",
           "length (table: list)",
           "required",
           "chainage of the step or the fault; a table: its chainages, increasing",
           {},
           {"transverse_step", "fault_crossing", "table"}},
          {"load_factor",
           "list of numbers",
           "required",
           "the table's ground-factor axis, increasing",
           {},
           {"table"}},
          {"offset",
           "length",
           "required",
           "offset along the fault trace",
           {},
           {"fault_crossing"},
           "in [-100 m, 100 m]"},
          {"crossing_angle",
           "angle",
           "required",
           "angle beta from the pipe axis to the fault trace",
           {},
           {"fault_crossing"},
           "in (0, 180) deg"},
          {"vertical_offset",
           "length",
           "0 m",
           "dip-slip offset of the far side, up +",
           {},
           {"fault_crossing"},
           "in [-100 m, 100 m]"},
          {"notes", "text", "none", "free text"},
      },
      "one pattern or a list of patterns (each a mapping with `type`), summed; a stage's "
      "ground_factor scales all but a table, whose load_factor axis it is."));
  s.push_back(InputSection(
      "loads.stages[]", "",
      {
          {"name", "text", "stage N", "shown in outputs"},
          {"temperature_change",
           "temperature difference",
           "previous stage's",
           "temperature change from installation",
           {},
           {},
           "in [-500, 500] K"},
          {"pressure",
           "pressure",
           "previous stage's",
           "internal pressure",
           {},
           {},
           "in [0, 1000 MPa]"},
          {"ground_factor",
           "number",
           "previous stage's",
           "multiplier of loads.ground_movement and of the ends' prescribed movements",
           {},
           {},
           "in [-10, 10]"},
          {"steps", "integer", "10", "load increments of the stage", {}, {}, "in [1, 100000]"},
      },
      "targets carry over from stage to stage; a stage needs temperature_change, pressure or "
      "ground_factor."));
  s.push_back(InputSection("loads.history", "",
                           {
                               {"cycles", "mapping", "none", "generated start-up/shut-down cycles"},
                               {"table", "mapping", "none", "a table of temperature and pressure"},
                               {"notes", "text", "none", "free text"},
                           },
                           "exactly one of cycles or table."));
  s.push_back(InputSection(
      "loads.history.cycles", "",
      {
          {"count", "integer", "required", "number of cycles", {}, {}, "in [1, 1000000]"},
          {"temperature_low",
           "temperature difference",
           "0 K",
           "temperature change at shut-down",
           {},
           {},
           "in [-500, 500] K"},
          {"temperature_high",
           "temperature difference",
           "required",
           "temperature change in operation, > temperature_low",
           {},
           {},
           "in [-500, 500] K"},
          {"pressure",
           "pressure",
           "none",
           "the same pressure low and high",
           {},
           {},
           "in [0, 1000 MPa]"},
          {"pressure_low",
           "pressure",
           "the last stage's",
           "pressure at shut-down",
           {},
           {},
           "in [0, 1000 MPa]"},
          {"pressure_high",
           "pressure",
           "pressure_low",
           "pressure in operation",
           {},
           {},
           "in [0, 1000 MPa]"},
          {"steps_heat", "integer", "10", "increments of each heat-up", {}, {}, "in [1, 100000]"},
          {"steps_cool", "integer", "10", "increments of each cool-down", {}, {}, "in [1, 100000]"},
          {"steps_hold",
           "integer",
           "0",
           "increments of a hold in operation (0: none)",
           {},
           {},
           "in [0, 100000]"},
      }));
  s.push_back(InputSection(
      "loads.history.table", "",
      {
          {"rows", "list", "required unless file",
           "rows `[label, temperature_change, pressure]`, e.g. `[2 h, 60 K, 10 MPa]`"},
          {"file", "path", "none",
           "CSV file instead of rows: a header line, then `label, temperature change, pressure`"},
          {"steps",
           "integer",
           "10",
           "increments from one row to the next",
           {},
           {},
           "in [1, 100000]"},
          {"notes", "text", "none", "free text"},
      }));
  const V& schedules = OutputSchedule::names();
  s.push_back(InputSection(
      "output", "",
      {
          {"profiles", "", "stage_ends", "when rows of profiles.csv are written", schedules},
          {"profiles_every",
           "integer",
           "none",
           "N for every_n_steps (alone: every_n_steps)",
           {},
           {},
           ">= 1"},
          {"vtu", "", "stage_ends", "when vtu/step_*.vtu files are written", schedules},
          {"vtu_every",
           "integer",
           "none",
           "N for every_n_steps (alone: every_n_steps)",
           {},
           {},
           ">= 1"},
          {"ratcheting_ratio",
           "number",
           "0.05",
           "ratchets when the last cycle's displacement change exceeds this times the first's",
           {},
           {},
           "in (0, 1]"},
          {"ratcheting_floor",
           "length",
           "0.01 mm",
           "and exceeds this; shakes down otherwise",
           {},
           {},
           "in [0, 1 m]"},
      }));
  s.push_back(InputSection(
      "strain_limits", "",
      {
          {"tensile", "strain", "none", "tensile strain limit: m/m (0.02) or per cent (2 %)"},
          {"compressive", "strain or `csa_z662`", "csa_z662",
           "compressive limit (magnitude), or CSA Z662 Annex C at each step's pressure"},
          {"yield_strength",
           "pressure",
           "none",
           "SMYS capping the hoop stress of the CSA limit",
           {},
           {},
           "in (0, 10 GPa]"},
      },
      "a strain is in (0, 20 %]."));
  return io::InputSchema(
      "pipeline", "Pipeline cases (`kind: pipeline`)",
      "A pipe of beam elements on soil springs, e.g. `cases/pipeline/*.yaml` (each explained in "
      "its comments). `[]` stands for each element of a list.",
      std::move(s));
}

}  // namespace

const io::InputSchema& pipeline_case_schema() {
  static const io::InputSchema schema = build();
  return schema;
}

}  // namespace aspi::cases
