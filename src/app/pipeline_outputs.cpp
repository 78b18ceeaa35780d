// Pipeline outputs: SI results converted to kN, mm and kN/m, named with their units.
#include "app/pipeline_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "app/summary_header.hpp"
#include "io/csv_writer.hpp"
#include "io/json_number.hpp"

namespace aspi::app {

using namespace report_unit;

namespace {

constexpr double kN = 1e3;   // N in one kN
constexpr double MPa = 1e6;  // Pa in one MPa

/// The extreme of one nodal field over the ends of all stages.
struct Extreme {
  double value = 0.0;
  double x = 0.0;
  std::string stage;
  bool set = false;
};

/// Extreme of value(profile, node, stage) over the nodes of every stage-end profile.
template <class Value, class Better>
Extreme envelope(const pipeline::PipelineAnalysis& a, const std::vector<pipeline::LoadStage>& st,
                 Value value, Better better) {
  Extreme e;
  const auto& profiles = a.stage_profiles();
  for (std::size_t s = 0; s < profiles.size(); ++s) {
    const pipeline::Profile& p = profiles[s];
    for (std::size_t i = 0; i < p.x.size(); ++i) {
      const double v = value(p, i, s);
      if (!e.set || better(v, e.value)) e = Extreme{v, p.x[i], st[s].name, true};
    }
  }
  return e;
}

void put_extreme(nlohmann::json& s, const std::string& key, const Extreme& e, double unit) {
  io::put_number(s, key, e.value / unit);
  io::put_number(s, key + "_chainage_m", e.x);
  s[key + "_stage"] = e.stage;
}

}  // namespace

nlohmann::json pipeline_summary(const PipelineCase& c, const pipeline::PipelineAnalysis& a,
                                double wall_s) {
  const pipeline::PipelineSetup& setup = c.setup;
  nlohmann::json s = nlohmann::json::object();
  s["case"] = c.name;
  s["case_file"] = c.file.string();
  s["title"] = c.title;
  s["kind"] = "pipeline";
  io::put_number(s, "length_m", setup.length);
  s["elements"] = setup.elements;
  io::put_number(s, "element_size_m", a.element_length());
  io::put_number(s, "diameter_mm", setup.pipe.D / mm);
  io::put_number(s, "wall_thickness_mm", setup.pipe.t / mm);
  nlohmann::json zones = nlohmann::json::array();
  for (const PipelineSoilZone& z : c.zones) {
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

  const auto& st = setup.stages;
  auto greater = [](double v, double best) { return v > best; };
  auto less = [](double v, double best) { return v < best; };
  // Stress-producing strain: the total strain less the free strain alpha dT - nu sigma_h / E
  // of the stage's loads (a restrained hot pipe is in compression, its free end is not).
  auto free_strain = [&](std::size_t stage) {
    return setup.pipe.free_strain(st[stage].dT, st[stage].pressure);
  };
  s["axial_strain_definition"] =
      "extreme fibre with bending, mechanical (total less alpha dT - nu sigma_h / E), tension +";
  put_extreme(s, "max_tensile_axial_strain",
              envelope(
                  a, st,
                  [&](const pipeline::Profile& p, std::size_t i, std::size_t k) {
                    return p.eps_max[i] - free_strain(k);
                  },
                  greater),
              1.0);
  put_extreme(s, "max_compressive_axial_strain",
              envelope(
                  a, st,
                  [&](const pipeline::Profile& p, std::size_t i, std::size_t k) {
                    return p.eps_min[i] - free_strain(k);
                  },
                  less),
              1.0);
  auto force = [](const pipeline::Profile& p, std::size_t i, std::size_t) { return p.N[i]; };
  const Extreme tension = envelope(a, st, force, greater);
  const Extreme compression = envelope(a, st, force, less);
  put_extreme(s, "max_axial_force_kN", tension, kN);
  put_extreme(s, "min_axial_force_kN", compression, kN);
  io::put_number(s, "max_abs_axial_force_kN",
                 std::max(std::abs(tension.value), std::abs(compression.value)) / kN);

  const pipeline::Profile& last = a.profile();
  io::put_number(s, "start_axial_displacement_mm", last.u.front().ux / mm);
  io::put_number(s, "end_axial_displacement_mm", last.u.back().ux / mm);
  int iterations = 0, cuts = 0;
  for (const pipeline::StepRecord& r : a.history()) {
    iterations += r.newton_iterations;
    cuts += r.cuts;
  }
  s["stages"] = st.size();
  s["steps"] = a.history().size();
  s["newton_iterations"] = iterations;
  s["step_cuts"] = cuts;
  io::put_number(s, "wall_time_s", wall_s);
  return s;
}

std::string pipeline_history_csv(const pipeline::PipelineAnalysis& a) {
  io::CsvWriter csv({"step", "stage", "stage_step", "load_factor", "temperature_change_K",
                     "pressure_MPa", "ground_factor", "newton_iterations", "step_cuts",
                     "max_axial_force_kN", "min_axial_force_kN", "max_axial_strain",
                     "min_axial_strain", "start_axial_displacement_mm",
                     "end_axial_displacement_mm"});
  const auto& h = a.history();
  for (std::size_t i = 0; i < h.size(); ++i) {
    const pipeline::StepRecord& r = h[i];
    csv.add_row({static_cast<double>(i + 1), static_cast<double>(r.stage + 1),
                 static_cast<double>(r.step), r.lambda, r.dT, r.pressure / MPa, r.ground_factor,
                 static_cast<double>(r.newton_iterations), static_cast<double>(r.cuts),
                 r.N_max / kN, r.N_min / kN, r.eps_max, r.eps_min, r.ux_start / mm, r.ux_end / mm});
  }
  return csv.str();
}

std::string pipeline_profiles_csv(const PipelineCase& c, const pipeline::PipelineAnalysis& a) {
  io::CsvWriter csv({"chainage_m",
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
                     "curvature_y_1_per_m",
                     "curvature_z_1_per_m",
                     "soil_axial_kN_per_m",
                     "soil_lateral_kN_per_m",
                     "soil_vertical_kN_per_m"});
  const pipeline::Profile& p = a.profile();
  const double gf = a.history().empty() ? 0.0 : a.history().back().ground_factor;
  const pipeline::GroundMovement& g = c.setup.ground;
  const double eps0 = a.history().empty() ? 0.0
                                          : c.setup.pipe.free_strain(a.history().back().dT,
                                                                     a.history().back().pressure);
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    double ground[3] = {0.0, 0.0, 0.0};
    if (g.kind != pipeline::GroundMovement::Kind::none)
      ground[g.component] = gf * g.at(p.x[i])[g.component];
    const pipeline::NodeDofs& u = p.u[i];
    csv.add_row({p.x[i],
                 u.ux / mm,
                 u.uy / mm,
                 u.uz / mm,
                 u.rx,
                 u.ry,
                 u.rz,
                 ground[0] / mm,
                 ground[1] / mm,
                 ground[2] / mm,
                 p.N[i] / kN,
                 0.5 * (p.eps_max[i] + p.eps_min[i]),
                 0.5 * (p.eps_max[i] + p.eps_min[i]) - eps0,
                 p.eps_max[i],
                 p.eps_min[i],
                 p.kappa_y[i],
                 p.kappa_z[i],
                 p.r_x[i] / kN_per_m,
                 p.r_y[i] / kN_per_m,
                 p.r_z[i] / kN_per_m});
  }
  return csv.str();
}

}  // namespace aspi::app
