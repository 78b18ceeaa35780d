// A study made concrete against its pipeline case: each sample's inputs and its case text.
#include "cases/uq_plan.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "cases/pipeline_case.hpp"
#include "core/errors.hpp"
#include "core/machine_memory.hpp"
#include "core/quantity.hpp"
#include "io/run_directory.hpp"
#include "uq/normal_distribution.hpp"

namespace aspi::cases {

namespace {

// Counters of the interface groups' rejection draws, far above the design's coordinates.
constexpr std::uint64_t kInterfaceCoordinates = std::uint64_t(1) << 40;
constexpr std::uint64_t kInterfaceGroupStride = std::uint64_t(1) << 32;

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw core::InputError({file.string(), 0, 0}, "", "cannot read the file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// "kN/m^3" -> "kN_per_m3": a unit as part of a CSV column name.
std::string unit_suffix(const std::string& unit) {
  if (unit.empty()) return "";
  std::string out = "_";
  for (char c : unit) {
    if (c == '/')
      out += "_per_";
    else if (c == ' ' || c == '*' || c == '.')
      out += '_';
    else if (c != '^')
      out += c;
  }
  return out;
}

std::string value_text(double si, const std::string& unit) {
  return unit.empty() ? core::format_number(si, 12) : core::format_quantity(si, unit, 12);
}

/// The SI value of a case or model node written with a unit of `unit`'s dimension.
double read_value(const YAML::Node& node, const std::string& unit) {
  if (!node.IsDefined() || !node.IsScalar()) throw std::invalid_argument("not a value");
  return core::parse_quantity(node.as<std::string>(), uq::dimension_of_unit(unit));
}

}  // namespace

YAML::Node find_case_node(YAML::Node root, const std::string& path) {
  YAML::Node node = root;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '.') {
      ++i;
      continue;
    }
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos || !node.IsSequence())
        return YAML::Node(YAML::NodeType::Undefined);
      const std::size_t index = std::stoul(path.substr(i + 1, close - i - 1));
      if (index >= node.size()) return YAML::Node(YAML::NodeType::Undefined);
      node.reset(node[index]);
      i = close + 1;
      continue;
    }
    const std::size_t end = std::min(path.find('.', i), path.find('[', i));
    const std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (!node.IsMap() || !node[key]) return YAML::Node(YAML::NodeType::Undefined);
    node.reset(node[key]);
    i = end == std::string::npos ? path.size() : end;
  }
  return node;
}

namespace {

std::size_t design_dimensions(const uq::Study& s, const std::vector<std::size_t>& field_terms) {
  std::size_t d = s.inputs.size();
  for (std::size_t t : field_terms) d += t;
  return std::max<std::size_t>(d, 1);
}

/// A Latin hypercube keeps one permutation of the rows per coordinate (4 bytes per row and
/// coordinate; a Monte Carlo design keeps nothing): refused up front, at the sample count,
/// when that alone exceeds this machine's memory.
void check_design_memory(const io::InputNode& study_root, bool overridden, std::size_t rows,
                         std::size_t dimensions) {
  const double machine = core::machine_memory_bytes();
  const double need = 4.0 * static_cast<double>(rows) * static_cast<double>(dimensions);
  if (machine <= 0.0 || need <= machine) return;
  const std::string what = "the Latin hypercube of " + std::to_string(rows) + " rows and " +
                           std::to_string(dimensions) + " coordinates needs " +
                           core::format_number(need / 1e9, 3) + " GB of memory; this machine has " +
                           core::format_number(machine / 1e9, 3) +
                           " GB (fewer samples, or method: monte_carlo)";
  if (overridden) throw core::InputError({}, "--samples", what);
  study_root.at("sampling").fail("samples", what);
}

}  // namespace

UqPlan::UqPlan(uq::Study study, std::size_t samples)
    : study_(std::move(study)), design_(uq::SamplingMethod::monte_carlo, 0, 1, 1) {
  const io::InputNode study_root = io::InputNode::load_file(study_.file);
  if (!std::filesystem::exists(study_.case_file))
    study_root.fail("case", "there is no file " + study_.case_file.string());
  case_source_ = read_text(study_.case_file);
  const PipelineCase base = read_pipeline_case_file(study_.case_file);
  const YAML::Node root = YAML::Load(case_source_);

  // Scalar targets exist and hold values of the input's dimension.
  for (std::size_t k = 0; k < study_.inputs.size(); ++k) {
    const uq::ScalarInput& in = study_.inputs[k];
    const YAML::Node n = find_case_node(YAML::Clone(root), in.target);
    const io::InputNode at = study_root.at("inputs")[k];
    if (!n.IsDefined() || !n.IsScalar())
      at.fail("target",
              "'" + in.target + "' is not a value of the case " + study_.case_file.string());
    try {
      read_value(n, in.unit);
    } catch (const std::exception& e) {
      at.fail("target", "'" + in.target + "' in the case is not a value in " +
                            (in.unit.empty() ? std::string("plain numbers") : in.unit) + ": " +
                            e.what());
    }
  }
  // Interface groups: the zones' model files and the fitted values in them.
  for (std::size_t g = 0; g < study_.interfaces.size(); ++g) {
    const uq::InterfaceGroup& group = study_.interfaces[g];
    const io::InputNode at = study_root.at("interface_parameters")[g];
    Interface it;
    std::vector<double> mean;
    for (int z : group.zones) {
      const YAML::Node model =
          find_case_node(YAML::Clone(root), "soil_zones[" + std::to_string(z) + "].axial.model");
      if (!model.IsDefined() || !model.IsScalar())
        at.fail("zones", "soil zone " + std::to_string(z) +
                             " of the case has no axial `law: interface` model file");
      const std::filesystem::path file =
          (study_.case_file.parent_path() / model.as<std::string>()).lexically_normal();
      it.model_files.push_back(file);
      it.model_texts.push_back(read_text(file));
    }
    const YAML::Node first = YAML::Load(it.model_texts.front());
    // The model's fit statistics (aspi calibrate's `fit` block), for an sd or correlation the
    // study takes from the model: the entry of each parameter's key.
    const YAML::Node fit = first["fit"];
    std::vector<int> fit_index(group.parameters.size(), -1);
    for (std::size_t j = 0; j < group.parameters.size(); ++j) {
      if (group.parameters[j].sd > 0.0 && !group.correlation_from_model) continue;
      const io::InputNode pn = at.at("parameters")[j];
      if (!fit || !fit["parameters"] || !fit["parameters"].IsSequence())
        pn.fail(group.parameters[j].sd > 0.0 ? "key" : "sd",
                it.model_files.front().string() +
                    " has no `fit` block (aspi calibrate writes one): give `sd` and the "
                    "`correlation` matrix in the study");
      for (std::size_t e = 0; e < fit["parameters"].size(); ++e)
        if (fit["parameters"][e]["key"] &&
            fit["parameters"][e]["key"].as<std::string>() == group.parameters[j].key)
          fit_index[j] = int(e);
      if (fit_index[j] < 0)
        pn.fail("key", "the `fit` of " + it.model_files.front().string() + " has no entry of '" +
                           group.parameters[j].key + "'");
    }
    Eigen::MatrixXd correlation = group.correlation;
    if (group.correlation_from_model) {
      try {
        for (std::size_t a = 0; a < group.parameters.size(); ++a)
          for (std::size_t b = 0; b < group.parameters.size(); ++b)
            correlation(Eigen::Index(a), Eigen::Index(b)) =
                fit["correlation"][std::size_t(fit_index[a])][std::size_t(fit_index[b])]
                    .as<double>();
      } catch (const YAML::Exception&) {
        at.fail("correlation", "the `fit.correlation` of " + it.model_files.front().string() +
                                   " is not a matrix of its fitted constants");
      }
    }
    std::vector<std::string> names;
    std::vector<double> sd, lower, upper;
    for (std::size_t j = 0; j < group.parameters.size(); ++j) {
      const uq::InterfaceParameter& p = group.parameters[j];
      const io::InputNode pn = at.at("parameters")[j];
      double sd_j = p.sd;
      if (!(sd_j > 0.0)) {
        const YAML::Node e = fit["parameters"][std::size_t(fit_index[j])]["sd"];
        try {
          sd_j = read_value(e, p.unit);
        } catch (const std::exception&) {
          pn.fail("sd", "the `fit` of " + it.model_files.front().string() + " gives '" + p.key +
                            "' no standard deviation in " +
                            (p.unit.empty() ? std::string("plain numbers") : p.unit) +
                            " (`none`: the data do not determine it); give `sd`");
        }
        if (!(sd_j > 0.0) || !std::isfinite(sd_j))
          pn.fail("sd", "the model's standard deviation of '" + p.key + "' is not > 0");
      }
      const YAML::Node v = find_case_node(YAML::Clone(first), p.key);
      double m = 0.0;
      try {
        m = read_value(v, p.unit);
      } catch (const std::exception& e) {
        pn.fail("key", "'" + p.key + "' of " + it.model_files.front().string() +
                           " is not a value in " + (p.unit.empty() ? "plain numbers" : p.unit) +
                           " (a fitted constant such as `auto` cannot be sampled)");
      }
      if (!(m >= p.lower && m <= p.upper))
        pn.fail("lower", "the model's value " + value_text(m, p.unit) + " lies outside the bounds");
      names.push_back(p.name);
      mean.push_back(m);
      sd.push_back(sd_j);
      lower.push_back(p.lower);
      upper.push_back(p.upper);
    }
    try {
      it.normal.emplace(names, mean, sd, correlation, lower, upper);
    } catch (const std::invalid_argument& e) {
      at.fail("correlation", e.what());
    }
    interfaces_.push_back(std::move(it));
  }
  // Fields: the zone's extent split into segments; one expansion per field.
  std::vector<std::size_t> terms;
  std::vector<int> field_zones;
  std::size_t coordinate = study_.inputs.size();
  for (std::size_t f = 0; f < study_.fields.size(); ++f) {
    const uq::FieldInput& in = study_.fields[f];
    const io::InputNode at = study_root.at("fields")[f];
    if (in.zone >= int(base.zones.size()))
      at.fail("zone",
              "the case has " + std::to_string(base.zones.size()) + " soil zones (0 first)");
    if (std::count(field_zones.begin(), field_zones.end(), in.zone))
      at.fail("zone", "one field per soil zone");
    field_zones.push_back(in.zone);
    const YAML::Node n =
        find_case_node(YAML::Clone(root), "soil_zones[" + std::to_string(in.zone) + "]." + in.key);
    if (!n.IsDefined())
      at.fail("key",
              "soil zone " + std::to_string(in.zone) + " of the case has no '" + in.key + "'");
    const double from = base.zones[std::size_t(in.zone)].from;
    const double to = std::size_t(in.zone) + 1 < base.zones.size()
                          ? base.zones[std::size_t(in.zone) + 1].from
                          : base.setup.length;
    const std::size_t n_seg =
        std::max<std::size_t>(1, std::size_t(std::ceil((to - from) / in.segment_length - 1e-9)));
    Field fd;
    std::vector<double> centres;
    const double step = (to - from) / double(n_seg);
    for (std::size_t s = 0; s < n_seg; ++s) {
      fd.starts.push_back(from + step * double(s));
      centres.push_back(from + step * (double(s) + 0.5));
    }
    fd.expansion.emplace(centres, in.covariance, in.correlation_length, in.energy);
    fd.first_coordinate = coordinate;
    coordinate += fd.expansion->terms();
    terms.push_back(fd.expansion->terms());
    fields_.push_back(std::move(fd));
  }
  base_ = samples > 0 ? samples : study_.samples;
  // With sensitivity the design holds A (rows 0..N-1) and B (rows N..2N-1).
  const std::size_t rows = study_.sensitivity.enabled ? 2 * base_ : base_;
  const std::size_t dimensions = design_dimensions(study_, terms);
  check_design_memory(study_root, samples > 0, rows, dimensions);
  design_ = uq::SamplingDesign(study_.method, study_.seed, rows, dimensions);
}

std::size_t UqPlan::runs() const {
  return study_.sensitivity.enabled ? base_ * (groups().size() + 2) : base_;
}

std::vector<std::string> UqPlan::groups() const {
  std::vector<std::string> g;
  for (const auto& in : study_.inputs) g.push_back(in.name);
  for (const auto& it : study_.interfaces)
    g.push_back("interface(" + it.parameters.front().name +
                (it.parameters.size() > 1 ? ", ..." : "") + ")");
  for (const auto& f : study_.fields) g.push_back(f.name);
  return g;
}

std::pair<std::size_t, std::size_t> UqPlan::row_and_variant(std::size_t run) const {
  if (!study_.sensitivity.enabled) return {run, 0};
  const std::size_t stride = groups().size() + 2;
  return {run / stride, run % stride};
}

std::size_t UqPlan::group_row(std::size_t run, std::size_t group) const {
  const auto [r, v] = row_and_variant(run);
  if (!study_.sensitivity.enabled) return r;
  if (v == 0) return r;
  if (v == 1) return r + base_;
  return v - 2 == group ? r + base_ : r;
}

std::vector<std::string> UqPlan::columns() const {
  std::vector<std::string> c;
  for (const auto& in : study_.inputs) c.push_back(in.name + unit_suffix(in.unit));
  for (const auto& g : study_.interfaces)
    for (const auto& p : g.parameters) c.push_back(p.name + unit_suffix(p.unit));
  for (std::size_t f = 0; f < fields_.size(); ++f)
    for (std::size_t s = 0; s < fields_[f].starts.size(); ++s)
      c.push_back(study_.fields[f].name + "_" + std::to_string(s) +
                  unit_suffix(study_.fields[f].unit));
  return c;
}

std::vector<SampleValue> UqPlan::values(std::size_t i) const {
  std::vector<SampleValue> out;
  const std::size_t n = study_.inputs.size();
  if (n > 0) {
    Eigen::VectorXd y(static_cast<Eigen::Index>(n));
    for (std::size_t k = 0; k < n; ++k)
      y(static_cast<Eigen::Index>(k)) = uq::normal_quantile(design_.uniform(group_row(i, k), k));
    const Eigen::VectorXd z = uq::GaussianCopula(study_.correlation).correlate(y);
    for (std::size_t k = 0; k < n; ++k) {
      const uq::ScalarInput& in = study_.inputs[k];
      out.push_back({in.name + unit_suffix(in.unit),
                     in.marginal.from_standard_normal(z(static_cast<Eigen::Index>(k))), in.unit});
    }
  }
  for (std::size_t g = 0; g < interfaces_.size(); ++g) {
    const std::vector<double> x = interfaces_[g].normal->sample(
        study_.seed, group_row(i, n + g), kInterfaceCoordinates + g * kInterfaceGroupStride);
    for (std::size_t j = 0; j < x.size(); ++j) {
      const uq::InterfaceParameter& p = study_.interfaces[g].parameters[j];
      out.push_back({p.name + unit_suffix(p.unit), x[j], p.unit});
    }
  }
  for (std::size_t f = 0; f < fields_.size(); ++f) {
    const Field& fd = fields_[f];
    const uq::FieldInput& in = study_.fields[f];
    Eigen::VectorXd xi(static_cast<Eigen::Index>(fd.expansion->terms()));
    const std::size_t row = group_row(i, n + interfaces_.size() + f);
    for (std::size_t k = 0; k < fd.expansion->terms(); ++k)
      xi(static_cast<Eigen::Index>(k)) =
          uq::normal_quantile(design_.uniform(row, fd.first_coordinate + k));
    const std::vector<double> g = fd.expansion->realise(xi);
    for (std::size_t s = 0; s < g.size(); ++s)
      out.push_back({in.name + "_" + std::to_string(s) + unit_suffix(in.unit),
                     in.marginal.from_standard_normal(g[s]), in.unit});
  }
  return out;
}

std::string UqPlan::case_text(std::size_t i, const std::vector<SampleValue>& values,
                              const std::filesystem::path& work_dir,
                              std::vector<std::filesystem::path>& written) const {
  YAML::Node root = YAML::Load(case_source_);
  std::size_t v = 0;
  for (const uq::ScalarInput& in : study_.inputs) {
    YAML::Node n = find_case_node(root, in.target);
    n = value_text(values[v++].si, in.unit);
  }
  for (std::size_t g = 0; g < interfaces_.size(); ++g) {
    const uq::InterfaceGroup& group = study_.interfaces[g];
    const std::size_t first = v;
    for (std::size_t z = 0; z < group.zones.size(); ++z) {
      YAML::Node model = YAML::Load(interfaces_[g].model_texts[z]);
      for (std::size_t j = 0; j < group.parameters.size(); ++j) {
        YAML::Node n = find_case_node(model, group.parameters[j].key);
        n = value_text(values[first + j].si, group.parameters[j].unit);
      }
      // The copy lives elsewhere: its soil file is named by its absolute path.
      if (model["soil"] && model["soil"].IsScalar())
        model["soil"] = std::filesystem::absolute(interfaces_[g].model_files[z].parent_path() /
                                                  model["soil"].as<std::string>())
                            .lexically_normal()
                            .string();
      YAML::Emitter e;
      e << model;
      const std::string name = "sample_" + std::to_string(i) + "_interface_" + std::to_string(g) +
                               "_zone_" + std::to_string(group.zones[z]) + ".yaml";
      io::RunDirectory(work_dir).write(name, std::string(e.c_str()) + "\n");
      written.push_back(work_dir / name);
      root["soil_zones"][std::size_t(group.zones[z])]["axial"]["model"] =
          std::filesystem::absolute(work_dir / name).string();
    }
    v = first + group.parameters.size();
  }
  // Fields last, highest zone first, so that the zone indices above stay those of the case.
  std::vector<std::size_t> order(fields_.size());
  for (std::size_t f = 0; f < order.size(); ++f) order[f] = f;
  std::sort(order.begin(), order.end(), [this](std::size_t a, std::size_t b) {
    return study_.fields[a].zone > study_.fields[b].zone;
  });
  std::vector<std::size_t> field_first(fields_.size());
  for (std::size_t f = 0; f < fields_.size(); ++f) {
    field_first[f] = v;
    v += fields_[f].starts.size();
  }
  for (std::size_t f : order) {
    const uq::FieldInput& in = study_.fields[f];
    YAML::Node zones = root["soil_zones"];
    YAML::Node rebuilt(YAML::NodeType::Sequence);
    for (std::size_t z = 0; z < zones.size(); ++z) {
      if (int(z) != in.zone) {
        rebuilt.push_back(zones[z]);
        continue;
      }
      for (std::size_t s = 0; s < fields_[f].starts.size(); ++s) {
        YAML::Node copy = YAML::Clone(zones[z]);
        copy["from"] = value_text(fields_[f].starts[s], "m");
        YAML::Node n = find_case_node(copy, in.key);
        n = value_text(values[field_first[f] + s].si, in.unit);
        rebuilt.push_back(copy);
      }
    }
    root["soil_zones"] = rebuilt;
  }
  YAML::Emitter e;
  e << root;
  return std::string(e.c_str()) + "\n";
}

}  // namespace aspi::cases
