// Pipeline case reader, the pipe: section, elastic constants, density and contents.
#include <limits>

#include "app/pipeline_case_parts.hpp"
#include "core/dimension.hpp"

namespace aspi::app {

namespace dim = core::dim;

PipeInput read_pipe(const io::InputNode& root) {
  const io::InputNode p = root.at("pipe");
  p.expect_keys({"diameter", "wall_thickness", "youngs_modulus", "poisson_ratio",
                 "thermal_expansion", "density", "contents_weight"});
  PipeInput pipe;
  pipeline::PipeProperties& pp = pipe.properties;
  pp.D = p.quantity_in("diameter", dim::length, 0.0, 10.0, false, true);
  pp.t = p.quantity_in("wall_thickness", dim::length, 0.0, 0.5 * pp.D, false, false);
  pp.E = p.quantity_in("youngs_modulus", dim::pressure, 0.0, 1e13, false, true);
  pp.nu = p.number_in("poisson_ratio", 0.0, 0.5, true, false);
  pp.alpha = p.quantity_in("thermal_expansion", dim::inverse_temperature, 0.0, 1e-3);
  pipe.geometry.D = pp.D;
  pipe.geometry.wall = pp.t;
  pipe.geometry.density = p.quantity_in("density", dim::density, 0.0, 1e5, false, true);
  pipe.geometry.contents_weight = p.has("contents_weight")
                                      ? p.quantity_in("contents_weight", dim::force_per_length, 0.0,
                                                      std::numeric_limits<double>::infinity())
                                      : 0.0;
  return pipe;
}

}  // namespace aspi::app
