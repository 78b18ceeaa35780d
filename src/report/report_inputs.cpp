// The resolved inputs of a run (inputs.json) and the copy of its case file (case.yaml).
#include "report/report_inputs.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/constants.hpp"
#include "io/json_number.hpp"
#include "report/summary_header.hpp"

namespace aspi::report {

using namespace report_unit;

namespace {
constexpr double deg = core::pi / 180.0;

nlohmann::json protocol_json(const cases::CaseDefinition& c) {
  nlohmann::json p = nlohmann::json::object();
  const drivers::ShearProtocol& pr = c.protocol;
  if (pr.cycles > 0) {
    p["type"] = "cyclic";
    io::put_number(p, "amplitude_mm", pr.amplitude / mm);
    p["cycles"] = pr.cycles;
    if (pr.post_cyclic_displacement > 0.0)
      io::put_number(p, "post_cyclic_displacement_mm", pr.post_cyclic_displacement / mm);
  } else {
    p["type"] = "monotonic";
    io::put_number(p, "displacement_mm",
                   (pr.monotonic_displacement > 0.0 ? pr.monotonic_displacement
                                                    : pr.post_cyclic_displacement) /
                       mm);
  }
  return p;
}
}  // namespace

nlohmann::json run_inputs_json(const cases::PreparedCase& prepared) {
  const cases::CaseDefinition& c = prepared.definition;
  nlohmann::json in = case_summary_header(c);
  in["case_file"] = c.file.empty() ? std::string() : std::filesystem::absolute(c.file).string();
  in["aspi_version"] = ASPI_VERSION;

  const drivers::InterfaceDefinition& i = c.interface;
  nlohmann::json model = nlohmann::json::object();
  model["name"] = i.name;
  model["surface"] = i.surface;
  model["soil"] = i.soil.name;
  io::put_number(model, "delta_peak_deg", i.delta_peak / deg);
  io::put_number(model, "delta_cs_deg", i.delta_cs / deg);
  io::put_number(model, "c_int_kPa", i.parameters.c_int / kPa);
  io::put_number(model, "R_n", i.R_n);
  io::put_number(model, "hardness_HRA", i.hardness_HRA);
  io::put_number(model, "shear_band_thickness_mm", i.parameters.t_s / mm);
  io::put_number(model, "n_b", i.parameters.n_b);
  in["interface"] = model;

  const drivers::SoilProperties& s = i.soil;
  nlohmann::json soil = nlohmann::json::object();
  soil["name"] = s.name;
  io::put_number(soil, "d50_mm", s.d50 / mm);
  io::put_number(soil, "void_ratio", s.e_0);
  io::put_number(soil, "unit_weight_kN_per_m3", s.unit_weight / 1e3);
  io::put_number(soil, "phi_peak_deg", s.phi_peak / deg);
  io::put_number(soil, "phi_cs_deg", s.phi_cs / deg);
  io::put_number(soil, "K0", s.K0);
  in["soil"] = soil;

  io::put_number(in, "suction_kPa", c.suction / kPa);
  in["protocol"] = protocol_json(c);
  io::put_number(in, "step_mm", c.step / mm);
  if (c.kind == cases::CaseKind::pullout) {
    nlohmann::json pipe = nlohmann::json::object();
    io::put_number(pipe, "diameter_mm", c.pipe.D / mm);
    io::put_number(pipe, "wall_thickness_mm", c.pipe.wall / mm);
    io::put_number(pipe, "density_kg_per_m3", c.pipe.density);
    io::put_number(pipe, "contents_weight_kN_per_m", c.pipe.contents_weight / kN_per_m);
    if (!c.ala_coating.empty()) pipe["ala_coating"] = c.ala_coating;
    in["pipe"] = pipe;
    io::put_number(in, "nominal_pressure_kPa", c.nominal_pressure / kPa);
    nlohmann::json derived = nlohmann::json::object();
    io::put_number(derived, "k_cns_kPa_per_mm", prepared.pullout.section.k_cns / kPa_per_mm);
    io::put_number(derived, "K0", prepared.pullout.section.K0);
    in["derived"] = derived;
  } else {
    const bool cns = c.normal.kind == interface::NormalCondition::Kind::constant_stiffness;
    nlohmann::json normal = nlohmann::json::object();
    normal["type"] = cns ? "cns" : "cnl";
    io::put_number(normal, "stress_kPa", c.normal_stress / kPa);
    if (cns) io::put_number(normal, "stiffness_kPa_per_mm", c.normal.stiffness / kPa_per_mm);
    in["normal"] = normal;
  }
  return in;
}

void write_run_inputs(const io::RunDirectory& directory, const cases::PreparedCase& prepared) {
  const std::filesystem::path& file = prepared.definition.file;
  std::string text;
  if (!file.empty()) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read the case file '" + file.string() + "' again");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
  }
  directory.write("case.yaml", text);
  directory.write_json("inputs.json", run_inputs_json(prepared));
}

}  // namespace aspi::report
