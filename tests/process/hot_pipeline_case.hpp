// The small pipeline case the process tests run, and the exit code of a shell command's status.
#pragma once

#include <sys/wait.h>

#include <string>

namespace aspi::test {

/// A 400 m hot pipe through three cycles: TzSimple1 axial springs (path dependent) and ALA
/// hyperbolic transverse springs, 2 + 3 x 8 increments. `title` names the test that runs it.
inline std::string hot_pipeline_case(const std::string& title) {
  return "kind: pipeline\ntitle: " + title + R"(
pipe: {diameter: 323.9 mm, wall_thickness: 9.5 mm, youngs_modulus: 207 GPa,
       poisson_ratio: 0.3, thermal_expansion: 11.7e-6 1/K, density: 7850 kg/m^3}
length: 400 m
element_size: 2 m
soil_zones:
  - from: 0 m
    cover: 1.2 m
    unit_weight: 18 kN/m^3
    friction_angle: 36 deg
    axial: {law: tz_simple1, type: 2, coating: fusion_bonded_epoxy, z50: 1.5 mm}
    lateral: {law: ala_hyperbolic}
    vertical: {law: ala_hyperbolic}
loads:
  stages:
    - {name: pressurise, pressure: 10 MPa, steps: 2}
  history:
    cycles: {count: 3, temperature_low: 0 K, temperature_high: 60 K, steps_heat: 4,
             steps_cool: 4}
)";
}

/// The exit code of a std::system status (-1 when the command did not exit normally).
inline int exit_code(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

}  // namespace aspi::test
