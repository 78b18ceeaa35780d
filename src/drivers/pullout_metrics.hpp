// Summary numbers of a pull-out test: peak, critical displacement, residual, cyclic factors.
#pragma once

#include <optional>
#include <vector>

#include "drivers/pullout.hpp"

namespace aspi::drivers {

struct CycleForces {
  double loading_peak;    ///< largest pull force of the cycle (N/m)
  double unloading_peak;  ///< largest push force of the cycle, as a magnitude (N/m)
};

struct PulloutMetrics {
  double peak_resistance;        ///< T_1: peak of the first pull (N/m)
  double critical_displacement;  ///< Audibert-Nyman u_c of the first pull (m)
  double peak_displacement;      ///< displacement at T_1, the first pull's peak (m)
  double residual_resistance;  ///< T at the end of the first 20 mm of pull, or its last point (N/m)
  double final_settlement;     ///< (m), down +
  std::vector<CycleForces> cycles;           ///< empty for monotonic tests
  std::optional<double> degradation_factor;  ///< T_u/T_1, T_u the last cycle's loading peak
  std::optional<double> post_cyclic_factor;  ///< T_p/T_1 of the post-cyclic pull
};

PulloutMetrics pullout_metrics(const std::vector<PulloutRecord>& history,
                               const ShearProtocol& protocol);

}  // namespace aspi::drivers
