// Stored DEM direct-shear curves, keyed by a content hash of their inputs; runs the missing ones.
#include "calibration/dem_test_store.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/content_hash.hpp"
#include "core/errors.hpp"
#include "io/run_directory.hpp"

namespace aspi::calibration {

namespace fs = std::filesystem;

namespace {

void put(std::ostringstream& o, const char* key, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  o << key << '=' << buf << '\n';
}

void put_material(std::ostringstream& o, const std::string& prefix, const dem::Material& m) {
  put(o, (prefix + ".density").c_str(), m.density);
  put(o, (prefix + ".kn_over_r").c_str(), m.kn_over_r);
  put(o, (prefix + ".ks_over_kn").c_str(), m.ks_over_kn);
  put(o, (prefix + ".friction_angle").c_str(), m.friction_angle);
  put(o, (prefix + ".rolling_stiffness").c_str(), m.rolling_stiffness);
  put(o, (prefix + ".rolling_strength").c_str(), m.rolling_strength);
  put(o, (prefix + ".restitution").c_str(), m.restitution);
  put(o, (prefix + ".surface_tension").c_str(), m.surface_tension);
}

std::string run_text(const std::string& command) {
  std::string out;
  if (FILE* p = popen(command.c_str(), "r")) {
    std::array<char, 256> buf{};
    while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
    if (pclose(p) != 0) return "";
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string history_csv(const std::vector<dem::ShearRecord>& rows) {
  std::ostringstream h;
  h.precision(10);
  h << "step,time_s,displacement_mm,shear_stress_kPa,normal_stress_kPa,dilation_mm,"
       "coordination,unbalanced_force_ratio,capillary_stress_zz_kPa,degree_of_saturation\n";
  for (const auto& r : rows)
    h << r.step << ',' << r.time << ',' << r.displacement * 1e3 << ',' << r.tau * 1e-3 << ','
      << r.sigma_n * 1e-3 << ',' << r.dilation * 1e3 << ',' << r.coordination << ',' << r.unbalanced
      << ',' << r.capillary_zz * 1e-3 << ',' << r.saturation << '\n';
  return h.str();
}

}  // namespace

std::string canonical_inputs(const dem::DirectShearSpec& s, long history_every) {
  std::ostringstream o;
  o << "format=" << kDemStoreFormat << '\n';
  put(o, "length", s.length);
  put(o, "width", s.width);
  put(o, "height", s.height);
  put(o, "d_min", s.d_min);
  put(o, "d_max", s.d_max);
  put(o, "porosity", s.porosity);
  put_material(o, "soil", s.soil);
  put_material(o, "surface", s.surface);
  put(o, "sphere_diameter", s.sphere_diameter);
  put(o, "roughness", s.roughness);
  put(o, "sigma_n", s.sigma_n);
  o << "cns=" << (s.cns ? 1 : 0) << '\n';
  put(o, "k_cns", s.cns ? s.k_cns : 0.0);
  put(o, "velocity", s.velocity);
  put(o, "displacement", s.displacement);
  o << "cycles=" << s.cycles << '\n';
  put(o, "amplitude", s.cycles > 0 ? s.amplitude : 0.0);
  put(o, "damping", s.damping);
  put(o, "gravity", s.gravity);
  put(o, "time_step_factor", s.time_step_factor);
  o << "seed=" << s.seed << '\n';
  put(o, "consolidation_tolerance", s.consolidation_tolerance);
  o << "max_consolidation_steps=" << s.max_consolidation_steps << '\n';
  o << "history_every=" << history_every << '\n';
  o << "threads=1\n";
  // Inputs the engine gained later enter only when they differ from their defaults, so curves
  // stored before they existed keep their hashes.
  if (s.capillary != "none") {
    o << "capillary=" << s.capillary << '\n';
    put(o, "suction", s.suction);
    put(o, "bridge_volume", s.bridge_volume);
    put(o, "contact_angle", s.contact_angle);
  }
  for (std::size_t i = 0; i < s.gradation.diameters.size(); ++i) {
    put(o, ("gradation.d" + std::to_string(i)).c_str(), s.gradation.diameters[i]);
    put(o, ("gradation.passing" + std::to_string(i)).c_str(), s.gradation.passing[i]);
  }
  if (s.across_spacing > 0.0) put(o, "across_spacing", s.across_spacing);
  for (std::size_t i = 0; i < s.zones.size(); ++i) {
    const std::string z = "zone" + std::to_string(i);
    put(o, (z + ".z_lo").c_str(), s.zones[i].z_lo);
    put(o, (z + ".z_hi").c_str(), s.zones[i].z_hi);
    put(o, (z + ".f_s").c_str(), s.zones[i].f_s);
    o << z << ".scale_surface_tension=" << (s.zones[i].scale_surface_tension ? 1 : 0) << '\n';
  }
  return o.str();
}

std::string content_hash(const std::string& canonical) {
  return core::hex16(core::fnv1a64(canonical));
}

DemTestStore::DemTestStore(fs::path root, std::string commit)
    : root_(std::move(root)), commit_(std::move(commit)) {}

bool DemTestStore::has(const std::string& hash) const {
  return fs::exists(root_ / hash / "history.csv") && fs::exists(root_ / hash / "metadata.json");
}

DemCurve DemTestStore::load(const std::string& hash) const {
  const fs::path dir = root_ / hash;
  DemCurve c;
  c.hash = hash;
  c.reused = true;
  {
    std::ifstream f(dir / "metadata.json");
    if (!f) throw core::InputError({(dir / "metadata.json").string(), 0, 0}, "", "cannot read");
    nlohmann::json j;
    try {
      f >> j;
      c.label = j.at("case").get<std::string>();
      c.seed = j.at("seed").get<std::uint64_t>();
      c.commit = j.at("commit").get<std::string>();
      c.wall_seconds = j.at("wall_time_s").get<double>();
      c.roughness = j.at("roughness_Rn").get<double>();
      c.particles = j.at("particles").get<int>();
    } catch (const std::exception& e) {
      throw core::InputError({(dir / "metadata.json").string(), 0, 0}, "", e.what());
    }
  }
  std::ifstream f(dir / "history.csv");
  if (!f) throw core::InputError({(dir / "history.csv").string(), 0, 0}, "", "cannot read");
  std::string line;
  std::getline(f, line);  // header
  int n = 1;
  while (std::getline(f, line)) {
    ++n;
    if (line.empty()) continue;
    std::istringstream in(line);
    dem::ShearRecord r;
    char comma = 0;
    double d = 0, tau = 0, sig = 0, v = 0, cap = 0;
    in >> r.step >> comma >> r.time >> comma >> d >> comma >> tau >> comma >> sig >> comma >> v >>
        comma >> r.coordination >> comma >> r.unbalanced >> comma >> cap;
    if (!in)
      throw core::InputError({(dir / "history.csv").string(), n, 1}, "", "malformed history row");
    // degree_of_saturation: a column of the entries made since the capillary tests (older, dry
    // ones end at the capillary stress and have S_r = 0).
    if (in >> comma) {
      if (comma != ',' || !(in >> r.saturation))
        throw core::InputError({(dir / "history.csv").string(), n, 1}, "",
                               "malformed degree_of_saturation column");
    }
    r.displacement = d * 1e-3;
    r.tau = tau * 1e3;
    r.sigma_n = sig * 1e3;
    r.dilation = v * 1e-3;
    r.capillary_zz = cap * 1e3;
    c.rows.push_back(r);
  }
  if (c.rows.size() < 3)
    throw core::InputError({(dir / "history.csv").string(), 0, 0}, "", "fewer than 3 rows");
  return c;
}

DemCurve DemTestStore::run_and_store(const dem::DirectShearSpec& spec, long history_every,
                                     const std::string& label) const {
  const std::string canonical = canonical_inputs(spec, history_every);
  DemCurve c;
  c.hash = content_hash(canonical);
  c.label = label;
  c.seed = spec.seed;
  c.commit = commit_;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    dem::DirectShear ds(spec);
    ds.sim().settings.threads = 1;
    ds.prepare();
    c.rows.push_back(ds.record());
    while (ds.phase() == dem::DirectShear::Phase::shear) {
      ds.advance(history_every);
      const dem::ShearRecord r = ds.record();
      if (!std::isfinite(r.tau) || !std::isfinite(r.sigma_n) || !std::isfinite(r.dilation))
        throw core::ComputationError("DEM " + label,
                                     "non-finite stress at step " + std::to_string(r.step));
      c.rows.push_back(r);
    }
    c.roughness = ds.roughness();
    int free = 0;
    for (std::size_t a = 0; a < ds.sim().particles.size(); ++a)
      if (ds.sim().particles.motion[a] == dem::Motion::free) ++free;
    c.particles = free;
  } catch (const std::invalid_argument& e) {
    throw core::ComputationError("DEM " + label, std::string("bad DEM input: ") + e.what());
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const core::ComputationError*>(&e)) throw;
    throw core::ComputationError("DEM " + label, e.what());
  }
  c.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json j;
  j["case"] = label;
  j["seed"] = spec.seed;
  j["commit"] = commit_;
  j["wall_time_s"] = c.wall_seconds;
  j["date"] = utc_now();
  j["roughness_Rn"] = c.roughness;
  j["particles"] = c.particles;
  j["threads"] = 1;
  j["hash"] = c.hash;
  j["format"] = kDemStoreFormat;
  const io::RunDirectory dir(root_ / c.hash);
  dir.write("inputs.txt", canonical);
  dir.write("history.csv", history_csv(c.rows));
  dir.write_json("metadata.json", j);  // last: its presence marks a complete entry
  return c;
}

DemCurve DemTestStore::get(const dem::DirectShearSpec& spec, long history_every,
                           const std::string& label) const {
  const std::string hash = content_hash(canonical_inputs(spec, history_every));
  if (has(hash)) return load(hash);
  return run_and_store(spec, history_every, label);
}

std::string engine_commit(const fs::path& source_dir) {
  const std::string dir = "'" + source_dir.string() + "'";
  const std::string head = run_text("git -C " + dir + " rev-parse --short=12 HEAD 2>/dev/null");
  if (head.empty()) return "unknown";
  const std::string dirty =
      run_text("git -C " + dir + " status --porcelain -- dem_reference/dem 2>/dev/null");
  return dirty.empty() ? head : head + "+dirty";
}

}  // namespace aspi::calibration
