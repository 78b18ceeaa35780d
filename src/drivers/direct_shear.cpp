// Direct-shear driver: slip increments with a Newton solve of the normal boundary condition.
#include "drivers/direct_shear.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "interface/material_point_state.hpp"

namespace aspi::drivers {

namespace {

using interface::IntegrationStatus;
using interface::MaterialPointState;
using interface::NormalCondition;

/// Solves the normal condition at slip u1; returns false if the point cannot be integrated.
bool solve_normal(MaterialPointState& point, const DirectShearSetup& setup, double u1,
                  std::string& why) {
  const double v0 = point.committed().gradients[1];
  double v = v0;
  if (setup.normal.kind == NormalCondition::Kind::constant_volume) {
    const bool ok = point.trial(u1, 0.0) == IntegrationStatus::reliable;
    if (!ok) why = point.message();
    return ok;
  }
  const double k =
      setup.normal.kind == NormalCondition::Kind::constant_stiffness ? setup.normal.stiffness : 0.0;
  const double scale = std::max(setup.sigma_n0, 1e3);
  for (int it = 0; it < 30; ++it) {
    if (point.trial(u1, v) != IntegrationStatus::reliable) {
      why = point.message();
      return false;
    }
    const double f = point.trial_state().forces[1] - (setup.sigma_n0 + k * v);
    if (std::abs(f) < 1e-11 * scale) return true;
    const double df = point.tangent()[3] - k;
    if (!(std::abs(df) > 0.0)) {
      why = "zero normal tangent";
      return false;
    }
    v -= f / df;
  }
  why = "normal condition did not converge in 30 Newton iterations";
  return false;
}

}  // namespace

std::vector<ShearRecord> run_direct_shear(const interface::InterfaceModel& model,
                                          const DirectShearSetup& setup) {
  MaterialPointState point(model, setup.sigma_n0, setup.external);
  std::vector<ShearRecord> history;
  auto record = [&]() {
    const auto& st = point.committed();
    history.push_back({st.gradients[0],
                       st.gradients[1],
                       st.forces[0],
                       st.forces[1],
                       {st.internal.begin(), st.internal.end()}});
  };
  record();
  double u = 0.0;
  long step = 0;
  for (double target : setup.protocol.turning_points()) {
    while (std::abs(target - u) > 1e-15) {
      double du = std::min(setup.du, std::abs(target - u)) * (target > u ? 1.0 : -1.0);
      std::string why;
      int cuts = 0;
      while (!solve_normal(point, setup, u + du, why)) {
        point.revert();
        if (++cuts > 12)
          throw std::runtime_error("direct shear: step " + std::to_string(step) + " at slip " +
                                   std::to_string(u * 1e3) + " mm failed after 12 cuts: " + why);
        du *= 0.5;
      }
      point.update();
      u += du;
      ++step;
      record();
    }
  }
  return history;
}

}  // namespace aspi::drivers
