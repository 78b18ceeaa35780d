// Pull-out summary numbers from a history (Audibert-Nyman u_c from the first pull).
#include "drivers/pullout_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "guidelines/audibert_nyman.hpp"

namespace aspi::drivers {

PulloutMetrics pullout_metrics(const std::vector<PulloutRecord>& history,
                               const ShearProtocol& protocol) {
  PulloutMetrics m{};
  // First pull: segment 0 (the monotonic test, or the first leg to +A).
  std::vector<double> u1, T1;
  for (const auto& r : history) {
    if (r.segment != 0) break;
    u1.push_back(r.u);
    T1.push_back(r.T);
  }
  const auto an = guidelines::audibert_nyman(u1, T1);
  m.peak_resistance = an.F_peak;
  m.critical_displacement = an.u_c;
  m.peak_displacement = an.u_peak;
  // Residual: the resistance after 20 mm of first pull, or at the end of the first pull.
  m.residual_resistance = T1.back();
  for (std::size_t i = 0; i < u1.size(); ++i)
    if (u1[i] >= 20e-3 - 1e-12) {
      m.residual_resistance = T1[i];
      break;
    }
  m.final_settlement = history.back().settlement;
  if (protocol.cycles > 0) {
    m.cycles.assign(protocol.cycles, {0.0, 0.0});
    for (const auto& r : history) {
      const int k = r.segment / 3;
      if (k >= protocol.cycles) continue;
      m.cycles[k].loading_peak = std::max(m.cycles[k].loading_peak, r.T);
      m.cycles[k].unloading_peak = std::max(m.cycles[k].unloading_peak, -r.T);
    }
    m.degradation_factor = m.cycles.back().loading_peak / m.peak_resistance;
    if (protocol.post_cyclic_displacement > 0.0) {
      double Tp = 0.0;
      for (const auto& r : history)
        if (r.segment == 3 * protocol.cycles) Tp = std::max(Tp, r.T);
      m.post_cyclic_factor = Tp / m.peak_resistance;
    }
  }
  return m;
}

}  // namespace aspi::drivers
