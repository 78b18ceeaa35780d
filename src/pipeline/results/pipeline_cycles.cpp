// Per-cycle envelopes and pipeline walking: peaks within each cycle, displacement changes from
// one cycle end to the next, and the shakedown/ratcheting criterion on them.
#include "pipeline/results/pipeline_cycles.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace aspi::pipeline::results {

nlohmann::json CycleEnvelope::save() const {
  return {{"cycle", cycle},
          {"first_step", first_step},
          {"last_step", last_step},
          {"eps_max", eps_max},
          {"eps_min", eps_min},
          {"N_max", N_max},
          {"N_min", N_min},
          {"sigma_vm_max", sigma_vm_max},
          {"eps_bending_max", eps_bending_max},
          {"ux_start", ux_start},
          {"ux_end", ux_end},
          {"walk_start", walk_start},
          {"walk_end", walk_end},
          {"du_max", du_max}};
}

CycleEnvelope CycleEnvelope::load(const nlohmann::json& j) {
  CycleEnvelope c;
  c.cycle = j.at("cycle").get<int>();
  c.first_step = j.at("first_step").get<int>();
  c.last_step = j.at("last_step").get<int>();
  c.eps_max = j.at("eps_max").get<double>();
  c.eps_min = j.at("eps_min").get<double>();
  c.N_max = j.at("N_max").get<double>();
  c.N_min = j.at("N_min").get<double>();
  c.sigma_vm_max = j.at("sigma_vm_max").get<double>();
  c.eps_bending_max = j.at("eps_bending_max").get<double>();
  c.ux_start = j.at("ux_start").get<double>();
  c.ux_end = j.at("ux_end").get<double>();
  c.walk_start = j.at("walk_start").get<double>();
  c.walk_end = j.at("walk_end").get<double>();
  c.du_max = j.at("du_max").get<double>();
  return c;
}

std::string cyclic_response(const std::vector<CycleEnvelope>& cycles, const CyclicCriterion& c) {
  if (cycles.empty()) return "";
  if (cycles.size() < 2) return "undetermined";
  const double first = cycles.front().du_max, last = cycles.back().du_max;
  return last > c.ratio * first && last > c.floor ? "ratcheting" : "shakedown";
}

PipelineCycles::PipelineCycles(pipeline::PipeProperties pipe) : pipe_(pipe) {}

void PipelineCycles::add(const StepTag& at, const pipeline::StepRecord& r,
                         const pipeline::Profile& p) {
  const std::size_t n = p.x.size();
  if (n == 0) return;  // not rank 0
  if (r.cycle != open_.cycle) close();
  const bool stage_end = r.lambda >= 1.0 - 1e-9;
  if (r.cycle == 0) {
    // Before any cycle, the last stage end is where the first cycle's walking is counted from.
    if (stage_end && cycles_.empty()) {
      ref_u_.resize(n);
      for (std::size_t i = 0; i < n; ++i) ref_u_[i] = {p.u[i].ux, p.u[i].uy, p.u[i].uz};
    }
    return;
  }
  const double eps0 = pipe_.free_strain(r.dT, r.pressure);
  double e_max = -1e300, e_min = 1e300, n_max = -1e300, n_min = 1e300, vm = 0.0, eb = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    e_max = std::max(e_max, p.eps_max[i] - eps0);
    e_min = std::min(e_min, p.eps_min[i] - eps0);
    n_max = std::max(n_max, p.N[i]);
    n_min = std::min(n_min, p.N[i]);
    if (i < p.sigma_vm.size()) vm = std::max(vm, p.sigma_vm[i]);
    if (i < p.eps_bending.size()) eb = std::max(eb, p.eps_bending[i]);
  }
  if (open_.cycle == 0) {
    open_ = CycleEnvelope{};
    open_.cycle = r.cycle;
    open_.first_step = at.step;
    open_.eps_max = e_max;
    open_.eps_min = e_min;
    open_.N_max = n_max;
    open_.N_min = n_min;
  }
  open_.last_step = at.step;
  open_.eps_max = std::max(open_.eps_max, e_max);
  open_.eps_min = std::min(open_.eps_min, e_min);
  open_.N_max = std::max(open_.N_max, n_max);
  open_.N_min = std::min(open_.N_min, n_min);
  open_.sigma_vm_max = std::max(open_.sigma_vm_max, vm);
  open_.eps_bending_max = std::max(open_.eps_bending_max, eb);
  if (stage_end) {
    open_has_end_ = true;
    open_.ux_start = p.u.front().ux;
    open_.ux_end = p.u.back().ux;
    end_u_.resize(n);
    for (std::size_t i = 0; i < n; ++i) end_u_[i] = {p.u[i].ux, p.u[i].uy, p.u[i].uz};
  }
}

void PipelineCycles::close() {
  if (open_.cycle == 0) return;
  if (open_has_end_) {
    const std::size_t n = end_u_.size();
    if (ref_u_.size() != n) ref_u_.assign(n, {0.0, 0.0, 0.0});  // from the unloaded pipe
    open_.walk_start = end_u_.front()[0] - ref_u_.front()[0];
    open_.walk_end = end_u_.back()[0] - ref_u_.back()[0];
    double du = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      du = std::max(du, std::hypot(end_u_[i][0] - ref_u_[i][0], end_u_[i][1] - ref_u_[i][1],
                                   end_u_[i][2] - ref_u_[i][2]));
    open_.du_max = du;
    cycles_.push_back(open_);
    ref_u_.swap(end_u_);
  }
  open_ = CycleEnvelope{};
  open_has_end_ = false;
}

void PipelineCycles::finish() { close(); }

namespace {

nlohmann::json field(const std::vector<std::array<double, 3>>& u) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& v : u) j.push_back({v[0], v[1], v[2]});
  return j;
}

std::vector<std::array<double, 3>> field(const nlohmann::json& j) {
  std::vector<std::array<double, 3>> u;
  for (const auto& v : j)
    u.push_back({v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>()});
  return u;
}

}  // namespace

nlohmann::json PipelineCycles::save() const {
  nlohmann::json j;
  j["cycles"] = nlohmann::json::array();
  for (const CycleEnvelope& c : cycles_) j["cycles"].push_back(c.save());
  j["open"] = open_.save();
  j["open_has_end"] = open_has_end_;
  j["end_u"] = field(end_u_);
  j["ref_u"] = field(ref_u_);
  return j;
}

void PipelineCycles::load(const nlohmann::json& j) {
  cycles_.clear();
  for (const auto& c : j.at("cycles")) cycles_.push_back(CycleEnvelope::load(c));
  open_ = CycleEnvelope::load(j.at("open"));
  open_has_end_ = j.at("open_has_end").get<bool>();
  end_u_ = field(j.at("end_u"));
  ref_u_ = field(j.at("ref_u"));
}

}  // namespace aspi::pipeline::results
