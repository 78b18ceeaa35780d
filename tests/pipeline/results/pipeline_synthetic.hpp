// Synthetic step records and profiles for the unit tests of the pipeline output accumulators.
#pragma once

#include "pipeline/pipeline_analysis.hpp"

namespace aspi::pipeline::results::testing {

/// A profile of n nodes at 10 m spacing: uniform strain `eps` (total, m/m) plus bending strain
/// `bend` at node `peak`, axial force N (N) and axial displacement ux(x) = ux0 + ux1 x / L (m).
inline pipeline::Profile profile(int n, double eps, double N, double ux0, double ux1, int peak = 0,
                                 double bend = 0.0) {
  pipeline::Profile p;
  for (int i = 0; i < n; ++i) {
    const double x = 10.0 * i;
    p.x.push_back(x);
    p.position.push_back({x, 0.0, 0.0});
    pipeline::NodeDofs u{};
    u.ux = ux0 + ux1 * i / (n - 1.0);
    p.u.push_back(u);
    p.r_x.push_back(1e3);
    p.r_y.push_back(0.0);
    p.r_z.push_back(0.0);
    p.N.push_back(i == peak ? 2.0 * N : N);
    p.kappa_y.push_back(0.0);
    p.kappa_z.push_back(0.0);
    const double b = i == peak ? bend : 0.0;
    p.eps_max.push_back(eps + b);
    p.eps_min.push_back(eps - b);
    p.sigma_vm.push_back(100e6 + (i == peak ? 50e6 : 0.0));
    p.eps_bending.push_back(b);
    p.ground.push_back({0.0, 0.0, 0.0});
  }
  return p;
}

inline pipeline::StepRecord record(int stage, int step, double lambda, int cycle = 0,
                                   double dT = 0.0, double pressure = 0.0) {
  pipeline::StepRecord r;
  r.stage = stage;
  r.step = step;
  r.lambda = lambda;
  r.cycle = cycle;
  r.dT = dT;
  r.pressure = pressure;
  r.newton_iterations = 2;
  return r;
}

}  // namespace aspi::pipeline::results::testing
