// The DEM input of one virtual test of a calibration spec.
#include "calibration/calibration_spec.hpp"

namespace aspi::calibration {

dem::DirectShearSpec dem_spec_of(const CalibrationSpec& spec, const VirtualTest& t,
                                 std::uint64_t seed) {
  dem::DirectShearSpec d = spec.dem.base;
  d.roughness = t.roughness;
  d.sigma_n = t.sigma_n;
  d.cns = t.cns;
  d.k_cns = t.k_cns;
  d.displacement = t.displacement;
  d.cycles = t.cycles;
  d.amplitude = t.cycles > 0 ? t.amplitude : d.amplitude;
  d.seed = seed;
  if (t.suction > 0.0) {
    const CapillarySettings& c = spec.dem.capillary;
    d.capillary = "laplace_young";
    d.suction = t.suction;
    d.contact_angle = c.contact_angle;
    d.soil.surface_tension = c.dem_surface_tension();
    d.surface.surface_tension = c.dem_surface_tension();
  }
  return d;
}

}  // namespace aspi::calibration
