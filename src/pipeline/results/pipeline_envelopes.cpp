// Pipeline envelopes: extremes with where and when, strain utilisation against the limits
// (CSA Z662 Annex C compressive capacity, docs/theory.md section 7), per-node envelopes.
#include "pipeline/results/pipeline_envelopes.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "guidelines/csa_z662.hpp"

namespace aspi::pipeline::results {

namespace {

bool greater(double v, double best) { return v > best; }
bool less(double v, double best) { return v < best; }
bool larger_magnitude(double v, double best) { return std::abs(v) > std::abs(best); }

void grow(std::vector<double>& v, std::size_t n, double init) {
  if (v.size() != n) v.assign(n, init);
}

}  // namespace

nlohmann::json Extreme::save() const {
  return {{"value", value},    {"x", x},    {"step", at.step}, {"stage", at.stage},
          {"cycle", at.cycle}, {"set", set}};
}

Extreme Extreme::load(const nlohmann::json& j) {
  Extreme e;
  e.value = j.at("value").get<double>();
  e.x = j.at("x").get<double>();
  e.at = {j.at("step").get<int>(), j.at("stage").get<int>(), j.at("cycle").get<int>()};
  e.set = j.at("set").get<bool>();
  return e;
}

double mechanical_strain(const pipeline::PipeProperties& pipe, const pipeline::StepRecord& r,
                         double total_strain) {
  return total_strain - pipe.free_strain(r.dT, r.pressure);
}

double compressive_limit(const pipeline::PipeProperties& pipe, const StrainLimits& limits,
                         double p) {
  if (!limits.csa_compressive()) return limits.compressive;
  return guidelines::csa_z662_compressive_strain_limit(pipe.t, pipe.D, p, pipe.E,
                                                       limits.yield_strength);
}

PipelineEnvelopes::PipelineEnvelopes(pipeline::PipeProperties pipe, StrainLimits limits)
    : pipe_(pipe), limits_(limits) {}

void PipelineEnvelopes::add(const StepTag& at, const pipeline::StepRecord& r,
                            const pipeline::Profile& p) {
  const std::size_t n = p.x.size();
  if (n == 0) return;  // not rank 0
  const double eps0 = pipe_.free_strain(r.dT, r.pressure);
  const double limit_c = compressive_limit(pipe_, limits_, r.pressure);
  if (x_m.size() != n) x_m = p.x;
  constexpr double inf = 1e300;
  grow(N_max_node, n, -inf);
  grow(N_min_node, n, inf);
  grow(eps_max_node, n, -inf);
  grow(eps_min_node, n, inf);
  grow(sigma_vm_node, n, 0.0);
  grow(ux_max_node, n, -inf);
  grow(ux_min_node, n, inf);
  grow(tensile_utilisation_node, n, 0.0);
  grow(compressive_utilisation_node, n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = p.x[i];
    const double e_t = p.eps_max[i] - eps0, e_c = p.eps_min[i] - eps0;
    tensile_strain.offer(e_t, x, at, greater);
    compressive_strain.offer(e_c, x, at, less);
    N_max.offer(p.N[i], x, at, greater);
    N_min.offer(p.N[i], x, at, less);
    if (i < p.sigma_vm.size()) sigma_vm.offer(p.sigma_vm[i], x, at, greater);
    if (i < p.eps_bending.size()) eps_bending.offer(p.eps_bending[i], x, at, greater);
    if (limits_.tensile > 0.0) {
      const double u_t = std::max(e_t, 0.0) / limits_.tensile;
      tensile_utilisation.offer(u_t, x, at, greater);
      tensile_utilisation_node[i] = std::max(tensile_utilisation_node[i], u_t);
    }
    const double u_c = std::max(-e_c, 0.0) / limit_c;
    const double before = compressive_utilisation.set ? compressive_utilisation.value : -1.0;
    compressive_utilisation.offer(u_c, x, at, greater);
    if (compressive_utilisation.value != before) compressive_limit_used = limit_c;
    compressive_utilisation_node[i] = std::max(compressive_utilisation_node[i], u_c);
    N_max_node[i] = std::max(N_max_node[i], p.N[i]);
    N_min_node[i] = std::min(N_min_node[i], p.N[i]);
    eps_max_node[i] = std::max(eps_max_node[i], e_t);
    eps_min_node[i] = std::min(eps_min_node[i], e_c);
    if (i < p.sigma_vm.size()) sigma_vm_node[i] = std::max(sigma_vm_node[i], p.sigma_vm[i]);
    ux_max_node[i] = std::max(ux_max_node[i], p.u[i].ux);
    ux_min_node[i] = std::min(ux_min_node[i], p.u[i].ux);
  }
  start_ux.offer(p.u.front().ux, p.x.front(), at, larger_magnitude);
  end_ux.offer(p.u.back().ux, p.x.back(), at, larger_magnitude);
}

nlohmann::json PipelineEnvelopes::save() const {
  nlohmann::json j;
  j["tensile_strain"] = tensile_strain.save();
  j["compressive_strain"] = compressive_strain.save();
  j["N_max"] = N_max.save();
  j["N_min"] = N_min.save();
  j["sigma_vm"] = sigma_vm.save();
  j["eps_bending"] = eps_bending.save();
  j["tensile_utilisation"] = tensile_utilisation.save();
  j["compressive_utilisation"] = compressive_utilisation.save();
  j["compressive_limit_used"] = compressive_limit_used;
  j["start_ux"] = start_ux.save();
  j["end_ux"] = end_ux.save();
  j["x_m"] = x_m;
  j["N_max_node"] = N_max_node;
  j["N_min_node"] = N_min_node;
  j["eps_max_node"] = eps_max_node;
  j["eps_min_node"] = eps_min_node;
  j["sigma_vm_node"] = sigma_vm_node;
  j["ux_max_node"] = ux_max_node;
  j["ux_min_node"] = ux_min_node;
  j["tensile_utilisation_node"] = tensile_utilisation_node;
  j["compressive_utilisation_node"] = compressive_utilisation_node;
  return j;
}

void PipelineEnvelopes::load(const nlohmann::json& j) {
  tensile_strain = Extreme::load(j.at("tensile_strain"));
  compressive_strain = Extreme::load(j.at("compressive_strain"));
  N_max = Extreme::load(j.at("N_max"));
  N_min = Extreme::load(j.at("N_min"));
  sigma_vm = Extreme::load(j.at("sigma_vm"));
  eps_bending = Extreme::load(j.at("eps_bending"));
  tensile_utilisation = Extreme::load(j.at("tensile_utilisation"));
  compressive_utilisation = Extreme::load(j.at("compressive_utilisation"));
  compressive_limit_used = j.at("compressive_limit_used").get<double>();
  start_ux = Extreme::load(j.at("start_ux"));
  end_ux = Extreme::load(j.at("end_ux"));
  x_m = j.at("x_m").get<std::vector<double>>();
  N_max_node = j.at("N_max_node").get<std::vector<double>>();
  N_min_node = j.at("N_min_node").get<std::vector<double>>();
  eps_max_node = j.at("eps_max_node").get<std::vector<double>>();
  eps_min_node = j.at("eps_min_node").get<std::vector<double>>();
  sigma_vm_node = j.at("sigma_vm_node").get<std::vector<double>>();
  ux_max_node = j.at("ux_max_node").get<std::vector<double>>();
  ux_min_node = j.at("ux_min_node").get<std::vector<double>>();
  tensile_utilisation_node = j.at("tensile_utilisation_node").get<std::vector<double>>();
  compressive_utilisation_node = j.at("compressive_utilisation_node").get<std::vector<double>>();
}

}  // namespace aspi::pipeline::results
