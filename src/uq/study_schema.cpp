// The schema of probabilistic studies: the keys read_study accepts, with units, bounds and meanings
// (docs/uq.md).
#include "uq/study_schema.hpp"

namespace aspi::uq {

namespace {

const std::vector<std::string> kDistributions = {"normal", "lognormal", "uniform",
                                                 "truncated_normal"};

/// The keys of a marginal, each in the variant (`distribution`) that takes it; values are
/// written in the entry's `unit` (a bare number when it has none).
std::vector<io::InputKey> marginal_keys() {
  return {
      {"unit", "text", "none (plain numbers)",
       "the unit the values are written in and the case's value takes, e.g. m, deg, kN/m^3"},
      {"distribution", "", "required",
       "marginal distribution: normal (mean, sd), lognormal (mean, sd of the variable itself, "
       "mean > 0), uniform (lower < upper), truncated_normal (mu, sigma of the parent normal, "
       "optional lower < upper)",
       kDistributions},
      {"mean", "in `unit`", "required", "mean of the variable", {}, {"normal", "lognormal"}},
      {"sd", "in `unit`", "required", "standard deviation, > 0", {}, {"normal", "lognormal"}},
      {"mu", "in `unit`", "required", "mean of the parent normal", {}, {"truncated_normal"}},
      {"sigma",
       "in `unit`",
       "required",
       "standard deviation of the parent normal, > 0",
       {},
       {"truncated_normal"}},
      {"lower",
       "in `unit`",
       "required (uniform), -inf (truncated_normal)",
       "lower bound",
       {},
       {"uniform", "truncated_normal"}},
      {"upper",
       "in `unit`",
       "required (uniform), +inf (truncated_normal)",
       "upper bound, > lower",
       {},
       {"uniform", "truncated_normal"}},
  };
}

std::vector<io::InputKey> with(std::vector<io::InputKey> first, std::vector<io::InputKey> more) {
  first.insert(first.end(), more.begin(), more.end());
  return first;
}

io::InputSchema build() {
  using io::InputSection;
  std::vector<InputSection> s;
  s.push_back(InputSection(
      "", "",
      {
          {"kind", "", "required", "a probabilistic study", {"uq_study"}},
          {"title", "text", "the file's name", "one line shown in the summary and report"},
          {"case", "path", "required", "the pipeline case (`kind: pipeline`) that is sampled"},
          {"sampling", "mapping", "required", "the design (`sampling.*`)"},
          {"inputs", "list", "none",
           "scalar inputs written into the case (`inputs[].*`), unique names"},
          {"correlations", "list", "none (independent)",
           "correlations of the scalar inputs' normal scores (Gaussian copula, "
           "`correlations[].*`)"},
          {"interface_parameters", "list", "none",
           "interface model constants drawn from the calibration's truncated multivariate "
           "normal (`interface_parameters[].*`)"},
          {"fields", "list", "none",
           "random fields along the line, one per soil zone (`fields[].*`)"},
          {"limits", "mapping", "none",
           "strain limits of the exceedance probabilities (`limits.*`)"},
          {"confidence",
           "number",
           "0.95",
           "level of the exceedance intervals",
           {},
           {},
           "in [0.5, 1)"},
          {"sensitivity", "mapping", "none (no Sobol indices)",
           "Sobol indices of the governing strain by the pick-freeze design "
           "(`sensitivity.*`; N (k + 2) runs for k input groups)"},
      },
      "A study needs at least one input, interface group or field. Sample i's inputs are a "
      "function of the seed, i and the sample count only (docs/uq.md)."));
  s.push_back(
      InputSection("sampling", "",
                   {
                       {"method",
                        "",
                        "required",
                        "monte_carlo or latin_hypercube (Sobol indices need monte_carlo)",
                        {"monte_carlo", "latin_hypercube"}},
                       {"samples",
                        "integer",
                        "required",
                        "number of samples N (`--samples` overrides)",
                        {},
                        {},
                        "in [1, 1000000]"},
                       {"seed", "integer", "1", "seed of the design", {}, {}, "in [0, 2147483647]"},
                   }));
  s.push_back(
      InputSection("inputs[]", "distribution",
                   with({{"name", "text", "required", "the input's name (column of samples.csv)"},
                         {"target", "text", "required",
                          "key path of the value in the case, e.g. soil_zones[0].cover, "
                          "loads.ground_movement.displacement"}},
                        marginal_keys())));
  s.push_back(
      InputSection("correlations[]", "",
                   {
                       {"between", "list", "required", "two input names, e.g. [cover, movement]"},
                       {"value",
                        "number",
                        "required",
                        "correlation of their normal scores (the matrix must be positive definite)",
                        {},
                        {},
                        "in (-1, 1)"},
                   }));
  s.push_back(InputSection(
      "interface_parameters[]", "",
      {
          {"zones", "list", "required",
           "soil zones (0 first) whose `axial.model` (law: interface) is replaced per sample"},
          {"parameters", "list", "required",
           "the model constants (`interface_parameters[].parameters[].*`); their means are the "
           "model file's values"},
          {"correlation", "list or `from_model`", "identity",
           "p x p correlation matrix of the constants (the calibration's), positive definite; "
           "`from_model`: the model file's `fit.correlation` (written by aspi calibrate)"},
      }));
  s.push_back(InputSection(
      "interface_parameters[].parameters[]", "",
      {
          {"name", "text", "required", "the constant's name (column of samples.csv)"},
          {"key", "text", "required", "key path in the model file, e.g. friction.delta_cs"},
          {"unit", "text", "none (plain numbers)", "unit of the value, e.g. deg"},
          {"sd", "in `unit`", "the model's `fit`",
           "standard deviation of the fit, finite and > 0; absent: the model file's "
           "`fit.parameters[]` entry of this `key`"},
          {"lower", "in `unit`", "-inf", "lower bound of the truncation"},
          {"upper", "in `unit`", "+inf", "upper bound of the truncation, > lower"},
      }));
  s.push_back(InputSection(
      "fields[]", "distribution",
      with({{"name", "text", "required", "the field's name (columns NAME_0, NAME_1, ...)"},
            {"zone",
             "integer",
             "required",
             "soil zone (0 first), one field per zone",
             {},
             {},
             ">= 0"},
            {"key", "text", "required", "zone-relative key path, e.g. cover, axial.friction_angle"},
            {"covariance",
             "",
             "required",
             "correlation function of the underlying normal field: exp(-|dx|/theta) or "
             "exp(-(dx/theta)^2)",
             {"exponential", "squared_exponential"}},
            {"correlation_length", "length", "required", "theta", {}, {}, "in (0, 1000 km]"},
            {"segment_length",
             "length",
             "required",
             "length of the segments the zone is split into (each takes the field at its "
             "centre)",
             {},
             {},
             "in (0, 1000 km]"},
            {"energy",
             "number",
             "0.99",
             "fraction of the field's variance the Karhunen-Loeve expansion keeps",
             {},
             {},
             "in [0.5, 1]"}},
           marginal_keys())));
  s.push_back(InputSection(
      "limits", "",
      {
          {"tensile_strain", "list", "none",
           "limits on the largest tensile strain (plain numbers, each in (0, 1))"},
          {"compressive_strain", "list", "none",
           "limits on the largest compressive strain, as magnitudes (each in (0, 1))"},
      },
      "The exceedance of utilisation 1 (the case's own strain limits) is always reported."));
  s.push_back(InputSection("sensitivity", "",
                           {
                               {"resamples",
                                "integer",
                                "200",
                                "bootstrap resamples of the index intervals",
                                {},
                                {},
                                "in [10, 100000]"},
                           }));
  return io::InputSchema(
      "uq_study", "Probabilistic studies (`kind: uq_study`, `aspi uq`)",
      "A study samples the uncertain inputs of one pipeline case and runs one pipeline per "
      "sample (`aspi uq STUDY --out DIR`); see docs/uq.md. Values of the marginals are "
      "written with the entry's `unit`.",
      std::move(s));
}

}  // namespace

const io::InputSchema& uq_study_schema() {
  static const io::InputSchema schema = build();
  return schema;
}

}  // namespace aspi::uq
