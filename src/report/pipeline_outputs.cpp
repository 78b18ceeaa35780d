// Pipeline outputs: observer-fed accumulators turned into summary.json, history.csv,
// profiles.csv, envelopes.csv and VTU/PVD files, SI converted to kN, mm, MPa and kN/m.
#include "report/pipeline_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <utility>

#include "core/logger.hpp"
#include "core/quantity.hpp"
#include "guidelines/csa_z662.hpp"
#include "io/csv_writer.hpp"
#include "io/json_number.hpp"
#include "report/summary_header.hpp"

namespace aspi::report {

using namespace report_unit;

namespace {

constexpr double kN = 1e3;   // N in one kN
constexpr double MPa = 1e6;  // Pa in one MPa

/// key, key_chainage_m, key_step, key_stage (name) and key_cycle of an extreme.
void put_extreme(nlohmann::json& s, const std::string& key, const results::Extreme& e, double unit,
                 const std::vector<pipeline::LoadStage>& stages) {
  io::put_number(s, key, e.set ? e.value / unit : 0.0);
  io::put_number(s, key + "_chainage_m", e.x);
  s[key + "_step"] = e.at.step;
  s[key + "_stage"] = e.at.stage < static_cast<int>(stages.size()) ? stages[e.at.stage].name : "";
  s[key + "_cycle"] = e.at.cycle;
}

/// Strips the header line of a CsvWriter's text.
std::string rows_of(const io::CsvWriter& csv) {
  const std::string text = csv.str();
  const std::size_t eol = text.find('\n');
  return eol == std::string::npos ? std::string() : text.substr(eol + 1);
}

std::string header_of(const std::vector<std::string>& columns) {
  std::string h;
  for (const std::string& c : columns) h += (h.empty() ? "" : ",") + c;
  return h + "\n";
}

/// The larger value of the elements beside node i of a per-element field.
double larger_beside(const std::vector<double>& per_element, std::size_t i) {
  double v = 0.0;
  if (i < per_element.size()) v = per_element[i];
  if (i > 0 && i - 1 < per_element.size()) v = std::max(v, per_element[i - 1]);
  return v;
}

/// The warning of an element rotation beyond the moderate-rotation element's validity: its
/// chord rotation (fixed-frame element) or its local rotation (corotational element).
std::string rotation_warning(const results::Extreme& e, bool local) {
  const std::string what =
      local ? "element local rotation (against its corotated frame) " : "element chord rotation ";
  const std::string remedy = local ? "refine the mesh"
                                   : "use `geometry: corotational`, refine the mesh or reduce "
                                     "the movement";
  return what + core::format_number(e.value, 3) + " rad at chainage " +
         core::format_quantity(e.x, "m", 6) + " (step " + std::to_string(e.at.step) +
         ") exceeds the moderate-rotation (von Karman) element's validity of " +
         core::format_number(pipeline::kChordRotationLimit, 3) +
         " rad: results from then on are not reliable; " + remedy;
}

nlohmann::json strain_checks(const cases::PipelineCase& c, const results::PipelineEnvelopes& e) {
  const pipeline::PipeProperties& pipe = c.setup.pipe;
  const results::StrainLimits& lim = e.limits();
  const std::vector<pipeline::LoadStage>& st = c.setup.stages;
  nlohmann::json j = nlohmann::json::object();
  j["strain_definition"] = "mechanical (total less alpha dT - nu sigma_h / E), extreme fibre";
  if (lim.tensile > 0.0) {
    io::put_number(j, "tensile_strain_limit", lim.tensile);
    j["tensile_strain_limit_source"] = "case (strain_limits.tensile)";
    put_extreme(j, "tensile_utilisation", e.tensile_utilisation, 1.0, st);
  } else {
    j["tensile_strain_limit_source"] = "not given (strain_limits.tensile): no tensile check";
  }
  io::put_number(j, "compressive_strain_limit", e.compressive_limit_used);
  if (lim.csa_compressive()) {
    j["compressive_strain_limit_source"] =
        "CSA Z662 Annex C: eps_c = 0.5 t/D - 0.0025 + 3000 (p D / (2 t E))^2 at the governing "
        "step's pressure";
    io::put_number(j, "compressive_strain_limit_unpressurised",
                   guidelines::csa_z662_compressive_strain_limit(pipe.t, pipe.D, 0.0, pipe.E,
                                                                 lim.yield_strength));
  } else {
    j["compressive_strain_limit_source"] = "case (strain_limits.compressive)";
  }
  put_extreme(j, "compressive_utilisation", e.compressive_utilisation, 1.0, st);
  double worst = e.compressive_utilisation.value;
  if (lim.tensile > 0.0) worst = std::max(worst, e.tensile_utilisation.value);
  io::put_number(j, "max_utilisation", worst);
  j["strain_checks_pass"] = worst <= 1.0;
  return j;
}

}  // namespace

const std::vector<std::string>& pipeline_profile_columns() {
  static const std::vector<std::string> columns = {"step",
                                                   "stage",
                                                   "cycle",
                                                   "load_factor",
                                                   "chainage_m",
                                                   "ux_mm",
                                                   "uy_mm",
                                                   "uz_mm",
                                                   "rx_rad",
                                                   "ry_rad",
                                                   "rz_rad",
                                                   "ground_ux_mm",
                                                   "ground_uy_mm",
                                                   "ground_uz_mm",
                                                   "axial_force_kN",
                                                   "axial_strain",
                                                   "mechanical_axial_strain",
                                                   "max_fibre_strain",
                                                   "min_fibre_strain",
                                                   "bending_strain",
                                                   "von_mises_stress_MPa",
                                                   "curvature_y_1_per_m",
                                                   "curvature_z_1_per_m",
                                                   "soil_axial_kN_per_m",
                                                   "soil_lateral_kN_per_m",
                                                   "soil_vertical_kN_per_m"};
  return columns;
}

PipelineOutputs::PipelineOutputs(const cases::PipelineCase& c,
                                 std::optional<io::RunDirectory> vtu_directory)
    : case_(c),
      vtu_directory_(std::move(vtu_directory)),
      envelopes_(c.setup.pipe, c.outputs.strain_limits),
      cycles_(c.setup.pipe) {
  if (vtu_directory_) profiles_part_ = vtu_directory_->path() / "profiles.csv.part";
}

void PipelineOutputs::observe(const pipeline::StepRecord& r, const pipeline::Profile& p) {
  ++steps_;
  if (p.x.empty()) return;  // ranks other than 0 hold no profile
  const results::StepTag at{steps_, r.stage, r.cycle};
  envelopes_.add(at, r, p);
  cycles_.add(at, r, p);
  last_ends_ = {p.u.front().ux, p.u.front().uy, p.u.front().uz,
                p.u.back().ux,  p.u.back().uy,  p.u.back().uz};
  std::copy(p.reaction_start.begin(), p.reaction_start.end(), last_reactions_.begin());
  std::copy(p.reaction_end.begin(), p.reaction_end.end(), last_reactions_.begin() + 6);
  for (std::size_t e = 0; e < p.chord_rotation.size() && e < p.x_element.size(); ++e)
    chord_rotation_.offer(p.chord_rotation[e], p.x_element[e], at, std::greater<double>());
  for (std::size_t e = 0; e < p.local_rotation.size() && e < p.x_element.size(); ++e)
    local_rotation_.offer(p.local_rotation[e], p.x_element[e], at, std::greater<double>());
  const results::Extreme& bound = validity_rotation();
  if (!rotation_warned_ && bound.value > pipeline::kChordRotationLimit) {
    core::log_warning(rotation_warning(bound, local_rotation_.set));
    rotation_warned_ = true;
  }
  const cases::StepPlace place = cases::step_place(r, case_.setup.stages);
  if (cases::output_due(case_.outputs.profiles, steps_, place)) add_profile_rows(at, r, p);
  if (vtu_directory_ && cases::output_due(case_.outputs.vtu, steps_, place)) write_vtu(at, r, p);
}

void PipelineOutputs::finish() { cycles_.finish(); }

void PipelineOutputs::add_profile_rows(const results::StepTag& at, const pipeline::StepRecord& r,
                                       const pipeline::Profile& p) {
  io::CsvWriter csv(pipeline_profile_columns());
  const double eps0 = case_.setup.pipe.free_strain(r.dT, r.pressure);
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    const pipeline::NodeDofs& u = p.u[i];
    const std::array<double, 3> g = i < p.ground.size() ? p.ground[i] : std::array<double, 3>{};
    const double eps_c = 0.5 * (p.eps_max[i] + p.eps_min[i]);
    csv.add_row({static_cast<double>(at.step),
                 static_cast<double>(r.stage + 1),
                 static_cast<double>(r.cycle),
                 r.lambda,
                 p.x[i],
                 u.ux / mm,
                 u.uy / mm,
                 u.uz / mm,
                 u.rx,
                 u.ry,
                 u.rz,
                 g[0] / mm,
                 g[1] / mm,
                 g[2] / mm,
                 p.N[i] / kN,
                 eps_c,
                 eps_c - eps0,
                 p.eps_max[i],
                 p.eps_min[i],
                 i < p.eps_bending.size() ? p.eps_bending[i] : 0.0,
                 i < p.sigma_vm.size() ? p.sigma_vm[i] / MPa : 0.0,
                 p.kappa_y[i],
                 p.kappa_z[i],
                 p.r_x[i] / kN_per_m,
                 p.r_y[i] / kN_per_m,
                 p.r_z[i] / kN_per_m});
  }
  const std::string rows = rows_of(csv);
  if (!profiles_part_) {
    profile_rows_ += rows;
    return;
  }
  open_profiles();
  profiles_out_ << rows;
  profiles_out_.flush();  // the rows of a completed step are on disk before the next one
  if (!profiles_out_) throw std::runtime_error("cannot write " + profiles_part_->string());
  profiles_bytes_ += rows.size();
}

void PipelineOutputs::open_profiles() {
  if (profiles_out_.is_open()) return;
  namespace fs = std::filesystem;
  const fs::path& part = *profiles_part_;
  fs::create_directories(part.parent_path());
  // Resuming a run that had finished (and renamed its part file) continues that file.
  const fs::path done = part.parent_path() / "profiles.csv";
  if (profiles_bytes_ > 0 && !fs::exists(part) && fs::exists(done)) fs::rename(done, part);
  if (fs::exists(part)) {
    if (fs::file_size(part) < profiles_bytes_)
      throw std::runtime_error(part.string() + " is shorter than its checkpoint says (" +
                               std::to_string(profiles_bytes_) + " bytes): rows are missing");
    fs::resize_file(part, profiles_bytes_);  // drop rows of steps after the checkpoint
  } else if (profiles_bytes_ > 0) {
    throw std::runtime_error(part.string() + " is missing: the checkpoint's rows are lost");
  }
  profiles_out_.open(part, std::ios::binary | std::ios::app);
  if (!profiles_out_) throw std::runtime_error("cannot open " + part.string());
  if (profiles_bytes_ == 0) {
    const std::string header = header_of(pipeline_profile_columns());
    profiles_out_ << header;
    profiles_bytes_ = header.size();
  }
}

void PipelineOutputs::finish_profiles() {
  if (!profiles_part_) return;
  open_profiles();
  profiles_out_.close();
  if (!profiles_out_) throw std::runtime_error("cannot write " + profiles_part_->string());
  std::filesystem::rename(*profiles_part_, profiles_part_->parent_path() / "profiles.csv");
}

std::string PipelineOutputs::profiles_csv() const {
  if (!profiles_part_) return header_of(pipeline_profile_columns()) + profile_rows_;
  std::filesystem::path file = *profiles_part_;
  if (!std::filesystem::exists(file)) file = file.parent_path() / "profiles.csv";
  std::ifstream in(file, std::ios::binary);
  if (!in) return header_of(pipeline_profile_columns());
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text.substr(0, std::min<std::size_t>(text.size(), profiles_bytes_));
}

void PipelineOutputs::write_vtu(const results::StepTag& at, const pipeline::StepRecord& r,
                                const pipeline::Profile& p) {
  const std::size_t n = p.x.size();
  const double eps0 = case_.setup.pipe.free_strain(r.dT, r.pressure);
  io::VtuArray displacement{"displacement_m", 3, {}}, rotation{"rotation_rad", 3, {}},
      ground{"ground_displacement_m", 3, {}}, relative{"relative_displacement_m", 3, {}},
      reaction{"soil_reaction_kN_per_m", 3, {}}, force{"axial_force_kN", 1, {}},
      eps_max{"max_fibre_strain", 1, {}}, eps_min{"min_fibre_strain", 1, {}},
      mech_max{"mechanical_max_strain", 1, {}}, mech_min{"mechanical_min_strain", 1, {}},
      bending{"bending_strain", 1, {}}, vm{"von_mises_stress_MPa", 1, {}},
      chainage{"chainage_m", 1, {}}, rotation_chord{"chord_rotation_rad", 1, {}},
      rotation_local{"local_rotation_rad", 1, {}};
  for (std::size_t i = 0; i < n; ++i) {
    const pipeline::NodeDofs& u = p.u[i];
    const std::array<double, 3> g = i < p.ground.size() ? p.ground[i] : std::array<double, 3>{};
    displacement.values.insert(displacement.values.end(), {u.ux, u.uy, u.uz});
    rotation.values.insert(rotation.values.end(), {u.rx, u.ry, u.rz});
    ground.values.insert(ground.values.end(), {g[0], g[1], g[2]});
    relative.values.insert(relative.values.end(), {u.ux - g[0], u.uy - g[1], u.uz - g[2]});
    reaction.values.insert(reaction.values.end(),
                           {p.r_x[i] / kN_per_m, p.r_y[i] / kN_per_m, p.r_z[i] / kN_per_m});
    force.values.push_back(p.N[i] / kN);
    eps_max.values.push_back(p.eps_max[i]);
    eps_min.values.push_back(p.eps_min[i]);
    mech_max.values.push_back(p.eps_max[i] - eps0);
    mech_min.values.push_back(p.eps_min[i] - eps0);
    bending.values.push_back(i < p.eps_bending.size() ? p.eps_bending[i] : 0.0);
    vm.values.push_back(i < p.sigma_vm.size() ? p.sigma_vm[i] / MPa : 0.0);
    chainage.values.push_back(p.x[i]);
    rotation_chord.values.push_back(larger_beside(p.chord_rotation, i));
    if (!p.local_rotation.empty())
      rotation_local.values.push_back(larger_beside(p.local_rotation, i));
  }
  std::vector<io::VtuArray> arrays = {displacement, rotation, ground,   relative,      reaction,
                                      force,        eps_max,  eps_min,  mech_max,      mech_min,
                                      bending,      vm,       chainage, rotation_chord};
  if (!p.local_rotation.empty()) arrays.push_back(rotation_local);
  // The interface model's state where it is the axial law (0 elsewhere, interface_law = 0).
  if (p.interface_shear_stress.size() == n) {
    io::VtuArray law{"interface_law", 1, {}}, tau{"interface_shear_stress_kPa", 1, {}},
        sigma{"interface_contact_pressure_kPa", 1, {}}, e{"interface_void_ratio", 1, {}},
        slip{"interface_plastic_slip_mm", 1, {}}, w{"interface_settlement_mm", 1, {}};
    auto value = [](double v, double unit) { return std::isfinite(v) ? v / unit : 0.0; };
    for (std::size_t i = 0; i < n; ++i) {
      law.values.push_back(std::isfinite(p.interface_shear_stress[i]) ? 1.0 : 0.0);
      tau.values.push_back(value(p.interface_shear_stress[i], kPa));
      sigma.values.push_back(value(p.interface_contact_pressure[i], kPa));
      e.values.push_back(value(p.interface_void_ratio[i], 1.0));
      slip.values.push_back(value(p.interface_plastic_slip[i], mm));
      w.values.push_back(value(p.interface_settlement[i], mm));
    }
    arrays.insert(arrays.end(), {law, tau, sigma, e, slip, w});
  }
  std::vector<std::array<double, 3>> points = p.position;
  if (points.size() != n) {
    points.assign(n, {0.0, 0.0, 0.0});
    for (std::size_t i = 0; i < n; ++i) points[i][0] = p.x[i];
  }
  char name[48];
  std::snprintf(name, sizeof name, "vtu/step_%06d.vtu", at.step);
  vtu_directory_->write(name, io::vtu_polyline(points, arrays, "displacement_m"));
  vtu_files_.push_back({static_cast<double>(at.step), name});
}

std::string PipelineOutputs::envelopes_csv() const {
  io::CsvWriter csv({"chainage_m", "max_axial_force_kN", "min_axial_force_kN",
                     "max_mechanical_strain", "min_mechanical_strain", "max_von_mises_stress_MPa",
                     "max_axial_displacement_mm", "min_axial_displacement_mm",
                     "tensile_utilisation", "compressive_utilisation"});
  const results::PipelineEnvelopes& e = envelopes_;
  for (std::size_t i = 0; i < e.x_m.size(); ++i)
    csv.add_row({e.x_m[i], e.N_max_node[i] / kN, e.N_min_node[i] / kN, e.eps_max_node[i],
                 e.eps_min_node[i], e.sigma_vm_node[i] / MPa, e.ux_max_node[i] / mm,
                 e.ux_min_node[i] / mm, e.tensile_utilisation_node[i],
                 e.compressive_utilisation_node[i]});
  return csv.str();
}

nlohmann::json PipelineOutputs::summary(const std::vector<pipeline::StepRecord>& history,
                                        double wall_s) const {
  const cases::PipelineCase& c = case_;
  const pipeline::PipelineSetup& setup = c.setup;
  const auto& st = setup.stages;
  nlohmann::json s = nlohmann::json::object();
  s["case"] = c.name;
  s["case_file"] = c.file.string();
  s["title"] = c.title;
  s["kind"] = "pipeline";
  io::put_number(s, "length_m", setup.length);
  s["elements"] = setup.elements;
  io::put_number(s, "element_size_m", setup.length / setup.elements);
  io::put_number(s, "diameter_mm", setup.pipe.D / mm);
  io::put_number(s, "wall_thickness_mm", setup.pipe.t / mm);
  nlohmann::json zones = nlohmann::json::array();
  for (const cases::PipelineSoilZone& z : c.zones) {
    nlohmann::json j = nlohmann::json::object();
    io::put_number(j, "from_m", z.from);
    io::put_number(j, "cover_m", z.cover);
    io::put_number(j, "vertical_stress_kPa", z.unit_weight * z.cover / kPa);
    j["axial_law"] = z.axial_law;
    if (z.axial_capacity > 0.0)
      io::put_number(j, "axial_capacity_kN_per_m", z.axial_capacity / kN_per_m);
    if (!z.interface_model.empty()) j["interface_model"] = z.interface_model;
    j["lateral_law"] = z.lateral_law;
    j["vertical_law"] = z.vertical_law;
    zones.push_back(j);
  }
  s["soil_zones"] = zones;

  const results::PipelineEnvelopes& e = envelopes_;
  s["axial_strain_definition"] =
      "extreme fibre with bending, mechanical (total less alpha dT - nu sigma_h / E), tension +";
  s["envelopes_over"] = "every converged increment";
  put_extreme(s, "max_tensile_axial_strain", e.tensile_strain, 1.0, st);
  put_extreme(s, "max_compressive_axial_strain", e.compressive_strain, 1.0, st);
  put_extreme(s, "max_axial_force_kN", e.N_max, kN, st);
  put_extreme(s, "min_axial_force_kN", e.N_min, kN, st);
  io::put_number(s, "max_abs_axial_force_kN",
                 std::max(std::abs(e.N_max.value), std::abs(e.N_min.value)) / kN);
  put_extreme(s, "max_von_mises_stress_MPa", e.sigma_vm, MPa, st);
  put_extreme(s, "max_bending_strain", e.eps_bending, 1.0, st);

  // End displacements: the final state, and the largest magnitude over the run.
  io::put_number(s, "start_axial_displacement_mm", last_ends_[0] / mm);
  io::put_number(s, "end_axial_displacement_mm", last_ends_[3] / mm);
  io::put_number(s, "start_lateral_displacement_mm", last_ends_[1] / mm);
  io::put_number(s, "end_lateral_displacement_mm", last_ends_[4] / mm);
  io::put_number(s, "start_vertical_displacement_mm", last_ends_[2] / mm);
  io::put_number(s, "end_vertical_displacement_mm", last_ends_[5] / mm);
  put_extreme(s, "max_abs_start_axial_displacement_mm", e.start_ux, mm, st);
  put_extreme(s, "max_abs_end_axial_displacement_mm", e.end_ux, mm, st);
  // Support reactions of the final state on the held end dofs (0 on free ones).
  nlohmann::json reactions = nlohmann::json::object();
  reactions["axes"] = "global x y z of the dofs; the support's force on the pipe, + along the axis";
  const char* ends[2] = {"start", "end"};
  const char* axes[3] = {"x", "y", "z"};
  for (int k = 0; k < 2; ++k)
    for (int c = 0; c < 3; ++c) {
      const std::string end = ends[k], axis = axes[c];
      io::put_number(reactions, end + "_force_" + axis + "_kN", last_reactions_[6 * k + c] / kN);
      io::put_number(reactions, end + "_moment_" + axis + "_kN_m",
                     last_reactions_[6 * k + 3 + c] / kN);
    }
  s["end_reactions"] = reactions;
  // Validity of the moderate-rotation element: its chord rotation, or in the corotational
  // element its local rotation.
  put_extreme(s, "max_element_chord_rotation_rad", chord_rotation_, 1.0, st);
  if (local_rotation_.set) {
    put_extreme(s, "max_element_local_rotation_rad", local_rotation_, 1.0, st);
    io::put_number(s, "element_local_rotation_limit_rad", pipeline::kChordRotationLimit);
  } else {
    io::put_number(s, "element_chord_rotation_limit_rad", pipeline::kChordRotationLimit);
  }
  nlohmann::json warnings = nlohmann::json::array();
  const results::Extreme& bound = validity_rotation();
  if (bound.set && bound.value > pipeline::kChordRotationLimit)
    warnings.push_back(rotation_warning(bound, local_rotation_.set));

  s["strain_checks"] = strain_checks(c, e);

  const std::vector<results::CycleEnvelope>& cycles = cycles_.cycles();
  if (!cycles.empty()) {
    nlohmann::json list = nlohmann::json::array();
    for (const results::CycleEnvelope& k : cycles) {
      nlohmann::json j = nlohmann::json::object();
      j["cycle"] = k.cycle;
      j["first_step"] = k.first_step;
      j["last_step"] = k.last_step;
      io::put_number(j, "max_tensile_axial_strain", k.eps_max);
      io::put_number(j, "max_compressive_axial_strain", k.eps_min);
      io::put_number(j, "max_axial_force_kN", k.N_max / kN);
      io::put_number(j, "min_axial_force_kN", k.N_min / kN);
      io::put_number(j, "max_von_mises_stress_MPa", k.sigma_vm_max / MPa);
      io::put_number(j, "max_bending_strain", k.eps_bending_max);
      io::put_number(j, "start_axial_displacement_mm", k.ux_start / mm);
      io::put_number(j, "end_axial_displacement_mm", k.ux_end / mm);
      io::put_number(j, "start_walking_mm", k.walk_start / mm);
      io::put_number(j, "end_walking_mm", k.walk_end / mm);
      io::put_number(j, "max_displacement_change_mm", k.du_max / mm);
      list.push_back(j);
    }
    s["cycles"] = list;
    s["cycle_count"] = cycles.size();
    const results::CyclicCriterion& crit = c.outputs.cyclic;
    s["cyclic_response"] = results::cyclic_response(cycles, crit);
    s["cyclic_response_criterion"] =
        "ratcheting when the last cycle's largest displacement change d_N (any node, from one "
        "cycle end to the next) exceeds " +
        core::format_number(100.0 * crit.ratio, 3) + " % of the first cycle's d_1 and " +
        core::format_number(crit.floor / mm, 3) + " mm; shakedown otherwise";
    const results::CycleEnvelope& last = cycles.back();
    const double walk =
        std::abs(last.walk_end) >= std::abs(last.walk_start) ? last.walk_end : last.walk_start;
    io::put_number(s, "walking_per_cycle_mm", walk / mm);
    io::put_number(s, "start_walking_last_cycle_mm", last.walk_start / mm);
    io::put_number(s, "end_walking_last_cycle_mm", last.walk_end / mm);
    io::put_number(s, "displacement_change_first_cycle_mm", cycles.front().du_max / mm);
    io::put_number(s, "displacement_change_last_cycle_mm", last.du_max / mm);
  }

  int iterations = 0, cuts = 0;
  for (const pipeline::StepRecord& r : history) {
    iterations += r.newton_iterations;
    cuts += r.cuts;
  }
  s["stages"] = st.size();
  s["steps"] = history.size();
  s["newton_iterations"] = iterations;
  s["step_cuts"] = cuts;
  s["vtu_files"] = vtu_files_.size();
  io::put_number(s, "wall_time_s", wall_s);
  // With --resume wall_time_s is this invocation's; the total counts the interrupted ones too.
  io::put_number(s, "wall_time_total_s", wall_before_s_ + wall_s);
  s["warnings"] = warnings;
  return s;
}

std::string PipelineOutputs::save() const {
  nlohmann::json j;
  j["steps"] = steps_;
  j["envelopes"] = envelopes_.save();
  j["cycles"] = cycles_.save();
  j["profile_rows"] = profile_rows_;
  j["profiles_bytes"] = profiles_bytes_;
  nlohmann::json files = nlohmann::json::array();
  for (const io::PvdEntry& f : vtu_files_) files.push_back({f.time, f.file});
  j["vtu_files"] = files;
  j["last_ends"] = last_ends_;
  j["last_reactions"] = last_reactions_;
  j["chord_rotation"] = chord_rotation_.save();
  j["local_rotation"] = local_rotation_.save();
  j["rotation_warned"] = rotation_warned_;
  j["wall_time_s"] = wall_before_s_ + elapsed_s_();
  return j.dump();
}

void PipelineOutputs::load(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text);
  steps_ = j.at("steps").get<int>();
  envelopes_.load(j.at("envelopes"));
  cycles_.load(j.at("cycles"));
  profile_rows_ = j.at("profile_rows").get<std::string>();
  profiles_bytes_ = j.at("profiles_bytes").get<std::uintmax_t>();
  if (profiles_out_.is_open()) profiles_out_.close();  // reopened, cut back, at the next row
  vtu_files_.clear();
  for (const auto& f : j.at("vtu_files"))
    vtu_files_.push_back({f.at(0).get<double>(), f.at(1).get<std::string>()});
  last_ends_ = j.at("last_ends").get<std::array<double, 6>>();
  last_reactions_ = j.at("last_reactions").get<std::array<double, 12>>();
  chord_rotation_ = results::Extreme::load(j.at("chord_rotation"));
  local_rotation_ = results::Extreme::load(j.at("local_rotation"));
  rotation_warned_ = j.at("rotation_warned").get<bool>();
  wall_before_s_ = j.at("wall_time_s").get<double>();
}

nlohmann::json pipeline_inputs_json(const cases::PipelineCase& c) {
  const pipeline::PipelineSetup& setup = c.setup;
  const pipeline::PipeProperties& pipe = setup.pipe;
  nlohmann::json j = nlohmann::json::object();
  j["case"] = c.name;
  j["title"] = c.title;
  j["aspi_version"] = ASPI_VERSION;
  nlohmann::json p = nlohmann::json::object();
  io::put_number(p, "diameter_mm", pipe.D / mm);
  io::put_number(p, "wall_thickness_mm", pipe.t / mm);
  io::put_number(p, "youngs_modulus_GPa", pipe.E / 1e9);
  io::put_number(p, "poisson_ratio", pipe.nu);
  io::put_number(p, "thermal_expansion_per_K", pipe.alpha);
  j["pipe"] = p;
  io::put_number(j, "length_m", setup.length);
  j["elements"] = setup.elements;
  io::put_number(j, "element_size_m", setup.length / setup.elements);
  nlohmann::json zones = nlohmann::json::object();
  for (std::size_t k = 0; k < c.zones.size(); ++k) {
    const cases::PipelineSoilZone& z = c.zones[k];
    nlohmann::json zj = nlohmann::json::object();
    io::put_number(zj, "from_m", z.from);
    io::put_number(zj, "cover_m", z.cover);
    io::put_number(zj, "unit_weight_kN_per_m3", z.unit_weight / 1e3);
    zj["axial_law"] = z.axial_law;
    if (z.axial_capacity > 0.0)
      io::put_number(zj, "axial_capacity_kN_per_m", z.axial_capacity / kN_per_m);
    if (!z.interface_model.empty()) zj["interface_model"] = z.interface_model;
    zj["lateral_law"] = z.lateral_law;
    zj["vertical_law"] = z.vertical_law;
    zones["zone_" + std::to_string(k + 1)] = zj;
  }
  j["soil_zones"] = zones;
  // End conditions: per dof held or free, and the prescribed movement at ground factor 1.
  nlohmann::json ends = nlohmann::json::object();
  const char* dofs[6] = {"ux_mm", "uy_mm", "uz_mm", "rx_rad", "ry_rad", "rz_rad"};
  for (int k = 0; k < 2; ++k) {
    const std::array<bool, 6>& held = k ? setup.fixed_end : setup.fixed_start;
    const std::array<double, 6>& value = k ? setup.prescribed_end : setup.prescribed_start;
    nlohmann::json e = nlohmann::json::object();
    for (int c = 0; c < 6; ++c) {
      if (!held[c]) {
        e[dofs[c]] = "free";
        continue;
      }
      io::put_number(e, dofs[c], c < 3 ? value[c] / mm : value[c]);
    }
    ends[k ? "end" : "start"] = e;
  }
  j["ends_at_ground_factor_1"] = ends;
  // Stages as a table would be long for thousands of cycles: the first few and the count.
  nlohmann::json stages = nlohmann::json::object();
  const std::size_t shown = std::min<std::size_t>(setup.stages.size(), 12);
  for (std::size_t k = 0; k < shown; ++k) {
    const pipeline::LoadStage& s = setup.stages[k];
    nlohmann::json sj = nlohmann::json::object();
    sj["name"] = s.name;
    io::put_number(sj, "temperature_change_K", s.dT);
    io::put_number(sj, "pressure_MPa", s.pressure / MPa);
    io::put_number(sj, "ground_factor", s.ground_factor);
    sj["steps"] = s.steps;
    sj["cycle"] = s.cycle;
    stages["stage_" + std::to_string(k + 1)] = sj;
  }
  j["stages"] = stages;
  j["stage_count"] = setup.stages.size();
  const results::StrainLimits& lim = c.outputs.strain_limits;
  nlohmann::json l = nlohmann::json::object();
  if (lim.tensile > 0.0) io::put_number(l, "tensile", lim.tensile);
  if (lim.csa_compressive())
    l["compressive"] = "csa_z662";
  else
    io::put_number(l, "compressive", lim.compressive);
  if (lim.yield_strength > 0.0) io::put_number(l, "yield_strength_MPa", lim.yield_strength / MPa);
  j["strain_limits"] = l;
  nlohmann::json o = nlohmann::json::object();
  o["profiles"] = cases::OutputSchedule::names()[static_cast<int>(c.outputs.profiles.kind)];
  o["vtu"] = cases::OutputSchedule::names()[static_cast<int>(c.outputs.vtu.kind)];
  if (c.outputs.profiles.kind == cases::OutputSchedule::Kind::every_n_steps)
    o["profiles_every"] = c.outputs.profiles.every;
  if (c.outputs.vtu.kind == cases::OutputSchedule::Kind::every_n_steps)
    o["vtu_every"] = c.outputs.vtu.every;
  io::put_number(o, "ratcheting_ratio", c.outputs.cyclic.ratio);
  io::put_number(o, "ratcheting_floor_mm", c.outputs.cyclic.floor / mm);
  j["output"] = o;
  return j;
}

std::string pipeline_history_csv(const std::vector<pipeline::StepRecord>& h) {
  io::CsvWriter csv({"step",
                     "stage",
                     "stage_step",
                     "cycle",
                     "load_factor",
                     "temperature_change_K",
                     "pressure_MPa",
                     "ground_factor",
                     "newton_iterations",
                     "step_cuts",
                     "max_axial_force_kN",
                     "min_axial_force_kN",
                     "max_axial_strain",
                     "min_axial_strain",
                     "max_von_mises_stress_MPa",
                     "max_bending_strain",
                     "start_axial_displacement_mm",
                     "end_axial_displacement_mm",
                     "start_reaction_x_kN",
                     "start_reaction_y_kN",
                     "start_reaction_z_kN",
                     "end_reaction_x_kN",
                     "end_reaction_y_kN",
                     "end_reaction_z_kN"});
  for (std::size_t i = 0; i < h.size(); ++i) {
    const pipeline::StepRecord& r = h[i];
    csv.add_row({static_cast<double>(i + 1),
                 static_cast<double>(r.stage + 1),
                 static_cast<double>(r.step),
                 static_cast<double>(r.cycle),
                 r.lambda,
                 r.dT,
                 r.pressure / MPa,
                 r.ground_factor,
                 static_cast<double>(r.newton_iterations),
                 static_cast<double>(r.cuts),
                 r.N_max / kN,
                 r.N_min / kN,
                 r.eps_max,
                 r.eps_min,
                 r.sigma_vm_max / MPa,
                 r.eps_bending_max,
                 r.ux_start / mm,
                 r.ux_end / mm,
                 r.reaction_start[0] / kN,
                 r.reaction_start[1] / kN,
                 r.reaction_start[2] / kN,
                 r.reaction_end[0] / kN,
                 r.reaction_end[1] / kN,
                 r.reaction_end[2] / kN});
  }
  return csv.str();
}

}  // namespace aspi::report
