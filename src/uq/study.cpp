// Reads a `kind: uq_study` file: the pipeline case, the sampling and the uncertain inputs
// (docs/uq.md).
#include "uq/study.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "core/quantity.hpp"
#include "uq/gaussian_copula.hpp"
#include "uq/study_schema.hpp"

namespace aspi::uq {

namespace dim = core::dim;

core::Dimension dimension_of_unit(const std::string& unit) {
  if (unit.empty()) return dim::dimensionless;
  core::Dimension d = core::parse_unit(unit).dimension;
  if (d == dim::temperature) d = dim::temperature_difference;
  return d;
}

namespace {

const double kInf = std::numeric_limits<double>::infinity();

std::string unit_of(const io::InputNode& n) {
  const std::string unit = n.text_or("unit", "");
  if (!unit.empty()) {
    try {
      core::parse_unit(unit);
    } catch (const std::exception& e) {
      n.fail("unit", e.what());
    }
  }
  return unit;
}

/// A marginal from `distribution:` and its parameters, in the dimension of `unit`; the keys of
/// `n` are those `section` accepts for that distribution.
Marginal read_marginal(const io::InputNode& n, const std::string& unit,
                       const io::InputSection& section) {
  const core::Dimension d = dimension_of_unit(unit);
  const std::string kind = section.choice(n, "distribution");
  section.expect_keys(n, kind);
  try {
    if (kind == "normal" || kind == "lognormal") {
      const double mean = n.quantity("mean", d);
      const double sd = n.quantity("sd", d);
      if (!(sd > 0.0)) n.fail("sd", "a standard deviation must be > 0");
      if (kind == "lognormal" && !(mean > 0.0)) n.fail("mean", "a lognormal mean must be > 0");
      return kind == "normal" ? Marginal::normal(mean, sd) : Marginal::lognormal(mean, sd);
    }
    if (kind == "uniform") {
      const double lo = n.quantity("lower", d), hi = n.quantity("upper", d);
      if (!(lo < hi)) n.fail("upper", "must be greater than lower");
      return Marginal::uniform(lo, hi);
    }
    const double mu = n.quantity("mu", d), sigma = n.quantity("sigma", d);
    const double lo = n.quantity_or("lower", d, -kInf), hi = n.quantity_or("upper", d, kInf);
    if (!(sigma > 0.0)) n.fail("sigma", "a standard deviation must be > 0");
    if (!(lo < hi)) n.fail("upper", "must be greater than lower");
    return Marginal::truncated_normal(mu, sigma, lo, hi);
  } catch (const std::invalid_argument& e) {
    if (dynamic_cast<const core::InputError*>(&e)) throw;
    n.fail("distribution", e.what());
  }
}

std::vector<ScalarInput> read_inputs(const io::InputNode& list) {
  std::vector<ScalarInput> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const io::InputNode n = list[i];
    const std::string unit = unit_of(n);
    ScalarInput s{n.text("name"), n.text("target"), unit,
                  read_marginal(n, unit, uq_study_schema().section("inputs[]")), n.location()};
    for (const ScalarInput& o : out)
      if (o.name == s.name) n.fail("name", "input '" + s.name + "' is named twice");
    out.push_back(std::move(s));
  }
  return out;
}

Eigen::MatrixXd read_matrix(const io::InputNode& n, const std::string& key, std::size_t size) {
  if (!n.has(key))
    return Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(size),
                                     static_cast<Eigen::Index>(size));
  const io::InputNode m = n.at(key);
  if (!m.is_sequence() || m.size() != size)
    n.fail(key, "expected a " + std::to_string(size) + " x " + std::to_string(size) +
                    " matrix (a list of rows), one row per parameter");
  const auto n_ = static_cast<Eigen::Index>(size);
  Eigen::MatrixXd R(n_, n_);
  for (std::size_t i = 0; i < size; ++i) {
    const io::InputNode row = m[i];
    if (!row.is_sequence() || row.size() != size)
      m.fail("",
             "row " + std::to_string(i + 1) + " must hold " + std::to_string(size) + " numbers");
    for (std::size_t j = 0; j < size; ++j)
      R(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = row[j].as_number();
  }
  try {
    GaussianCopula check(R);
  } catch (const std::invalid_argument& e) {
    n.fail(key, e.what());
  }
  return R;
}

std::vector<int> read_zones(const io::InputNode& n) {
  std::vector<int> zones;
  const io::InputNode z = n.at("zones");
  if (!z.is_sequence() || z.size() == 0)
    n.fail("zones", "expected a list of zone indices (0 first)");
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double v = z[i].as_number();
    if (!(v >= 0.0) || v != std::floor(v)) z[i].fail("", "a zone index is an integer >= 0");
    zones.push_back(int(v));
  }
  return zones;
}

InterfaceGroup read_interface(const io::InputNode& n) {
  uq_study_schema().section("interface_parameters[]").expect_keys(n);
  InterfaceGroup g;
  g.location = n.location();
  g.zones = read_zones(n);
  const io::InputNode list = n.at("parameters");
  if (!list.is_sequence() || list.size() == 0)
    n.fail("parameters", "expected a list of model constants");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const io::InputNode p = list[i];
    uq_study_schema().section("interface_parameters[].parameters[]").expect_keys(p);
    InterfaceParameter q;
    q.name = p.text("name");
    q.key = p.text("key");
    q.unit = unit_of(p);
    const core::Dimension d = dimension_of_unit(q.unit);
    if (p.has("sd")) {
      q.sd = p.quantity("sd", d);
      if (!(q.sd > 0.0) || !std::isfinite(q.sd)) p.fail("sd", "must be finite and > 0");
    }
    q.lower = p.quantity_or("lower", d, -kInf);
    q.upper = p.quantity_or("upper", d, kInf);
    if (!(q.lower < q.upper)) p.fail("upper", "must be greater than lower");
    q.location = p.location();
    g.parameters.push_back(q);
  }
  g.correlation_from_model = n.has("correlation") && n.at("correlation").is_scalar() &&
                             n.text("correlation") == "from_model";
  g.correlation = g.correlation_from_model
                      ? Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(g.parameters.size()),
                                                  static_cast<Eigen::Index>(g.parameters.size()))
                      : read_matrix(n, "correlation", g.parameters.size());
  return g;
}

FieldInput read_field(const io::InputNode& n) {
  FieldInput f{n.text("name"),
               0,
               "",
               "",
               Marginal::uniform(0.0, 1.0),
               FieldCovariance::exponential,
               0.0,
               0.0,
               0.99,
               {}};
  f.key = n.text("key");
  f.unit = unit_of(n);
  f.location = n.location();
  const io::InputSection& keys = uq_study_schema().section("fields[]");
  f.marginal = read_marginal(n, f.unit, keys);
  f.zone = keys.read_integer(n, "zone");
  f.covariance = field_covariance_from_name(keys.choice(n, "covariance"));
  f.correlation_length = keys.read(n, "correlation_length");
  f.segment_length = keys.read(n, "segment_length");
  f.energy = keys.read_or(n, "energy", 0.99);
  return f;
}

}  // namespace

Study read_study(const io::InputNode& root) {
  const io::InputSchema& schema = uq_study_schema();
  schema.section("").expect_keys(root);
  if (schema.section("").choice(root, "kind") != "uq_study") root.fail("kind", "expected uq_study");
  Study s;
  s.file = root.file();
  s.title = root.text_or("title", s.file.stem().string());
  s.case_file = root.path("case");
  const io::InputNode sampling = root.at("sampling");
  schema.section("sampling").expect_keys(sampling);
  s.method = sampling_method_from_name(schema.section("sampling").choice(sampling, "method"));
  s.samples = std::size_t(schema.section("sampling").read_integer(sampling, "samples"));
  s.seed = std::uint64_t(schema.section("sampling").read_integer_or(sampling, "seed", 1));
  s.confidence = schema.section("").read_or(root, "confidence", 0.95);
  if (root.has("inputs")) s.inputs = read_inputs(root.at("inputs"));
  s.correlation =
      Eigen::MatrixXd::Identity(Eigen::Index(s.inputs.size()), Eigen::Index(s.inputs.size()));
  if (root.has("correlations")) {
    const io::InputNode list = root.at("correlations");
    std::map<std::string, Eigen::Index> index;
    for (std::size_t i = 0; i < s.inputs.size(); ++i) index[s.inputs[i].name] = Eigen::Index(i);
    for (std::size_t k = 0; k < list.size(); ++k) {
      const io::InputNode c = list[k];
      schema.section("correlations[]").expect_keys(c);
      const io::InputNode pair = c.at("between");
      if (!pair.is_sequence() || pair.size() != 2)
        c.fail("between", "expected two input names, e.g. [cover, movement]");
      const std::string a = pair[0].as_text(), b = pair[1].as_text();
      if (!index.count(a)) pair[0].fail("", "no input is named '" + a + "'");
      if (!index.count(b)) pair[1].fail("", "no input is named '" + b + "'");
      if (a == b) c.fail("between", "an input's correlation with itself is 1");
      const double r = schema.section("correlations[]").read(c, "value");
      s.correlation(index[a], index[b]) = s.correlation(index[b], index[a]) = r;
    }
    try {
      GaussianCopula check(s.correlation);
    } catch (const std::invalid_argument& e) {
      root.fail("correlations", e.what());
    }
  }
  if (root.has("interface_parameters")) {
    const io::InputNode list = root.at("interface_parameters");
    if (!list.is_sequence()) root.fail("interface_parameters", "expected a list of groups");
    for (std::size_t i = 0; i < list.size(); ++i) s.interfaces.push_back(read_interface(list[i]));
  }
  if (root.has("fields")) {
    const io::InputNode list = root.at("fields");
    for (std::size_t i = 0; i < list.size(); ++i) s.fields.push_back(read_field(list[i]));
  }
  if (root.has("limits")) {
    const io::InputNode l = root.at("limits");
    schema.section("limits").expect_keys(l);
    auto read_list = [&l](const std::string& key) {
      std::vector<double> v;
      if (!l.has(key)) return v;
      const io::InputNode list = l.at(key);
      if (!list.is_sequence()) l.fail(key, "expected a list of strains, e.g. [0.02, 0.025]");
      for (std::size_t i = 0; i < list.size(); ++i) {
        const double x = list[i].as_number();
        if (!(x > 0.0 && x < 1.0)) list[i].fail("", "a strain limit lies in (0, 1)");
        v.push_back(x);
      }
      return v;
    };
    s.limits.tensile_strain = read_list("tensile_strain");
    s.limits.compressive_strain = read_list("compressive_strain");
  }
  if (root.has("sensitivity")) {
    const io::InputNode n = root.at("sensitivity");
    schema.section("sensitivity").expect_keys(n);
    s.sensitivity.enabled = true;
    s.sensitivity.resamples =
        std::size_t(schema.section("sensitivity").read_integer_or(n, "resamples", 200));
    if (s.method != SamplingMethod::monte_carlo)
      sampling.fail("method",
                    "Sobol indices (sensitivity) need method: monte_carlo: the "
                    "pick-freeze design takes two independent sample matrices");
  }
  if (s.inputs.empty() && s.interfaces.empty() && s.fields.empty())
    root.fail("inputs", "a study needs at least one uncertain input, interface group or field");
  return s;
}

Study read_study_file(const std::filesystem::path& file) {
  const io::InputNode root = io::InputNode::load_file(file);
  Study s = read_study(root);
  s.text = root.sources().front().text;
  return s;
}

}  // namespace aspi::uq
