// The schema of element-test case files: the keys read_case accepts, with units and meanings.
#include "cases/case_file_schema.hpp"

#include "cases/pipe_schema_rows.hpp"

namespace aspi::cases {

namespace {

const std::vector<std::string> kPullout = {"pullout"};
const std::vector<std::string> kShear = {"direct_shear"};
const std::vector<std::string> kBoth = {"pullout", "direct_shear"};

io::InputSchema build() {
  using io::InputSection;
  std::vector<InputSection> s;
  s.push_back(InputSection(
      "", "kind",
      {
          {"kind", "", "required", "the element test", {"pullout", "direct_shear"}},
          {"title", "text", "required", "one line shown in outputs and reports"},
          {"interface", "path or mapping", "required",
           "interface model file (relative to this file) or the model inline (interface models "
           "below)"},
          {"pipe", "mapping", "required", "the pipe section (`pipe.*`)", {}, kPullout},
          {"box", "mapping", "required", "the test box (`box.*`)", {}, kPullout},
          {"normal",
           "mapping",
           "required",
           "the normal boundary condition (`normal.*`)",
           {},
           kShear},
          {"suction",
           "pressure",
           "0 kPa",
           "matric suction s, constant during shearing (> 0 needs a soil with `retention`)",
           {},
           {},
           "in [0, 100 MPa]"},
          {"protocol", "mapping", "required", "the displacement protocol (`protocol.*`)"},
          // 0.1 mm keeps the Audibert-Nyman u_c of the smoothest surface (0.77 mm) resolved by
          // several steps.
          {"step", "length", "0.01 mm", "displacement increment", {}, {}, "in (0, 0.1 mm]"},
          {"measured", "mapping", "none",
           "results of the real test, for comparison (`measured.*`)"},
          {"notes", "text", "none", "free text"},
      }));
  s.push_back(
      InputSection("pipe", "",
                   {
                       pipe_rows::diameter(),
                       pipe_rows::wall_thickness(),
                       pipe_rows::density(),
                       pipe_rows::contents_weight(),
                       {"ala_coating",
                        "",
                        "none",
                        "ALA 2001 coating class of the guideline baseline (`aspi validate`)",
                        {"concrete", "coal_tar", "rough_steel", "smooth_steel",
                         "fusion_bonded_epoxy", "polyethylene"}},
                   }));
  s.push_back(InputSection("box", "",
                           {
                               {"nominal_pressure",
                                "pressure",
                                "required",
                                "sigma_c', the vertical (net) pressure at the pipe centre",
                                {},
                                {},
                                "in (0, 100 MPa]"},
                           }));
  s.push_back(InputSection("normal", "type",
                           {
                               {"type",
                                "",
                                "required",
                                "constant normal load or constant normal stiffness",
                                {"cnl", "cns"}},
                               {"stress",
                                "pressure",
                                "required",
                                "normal stress sigma_n (initial for CNS), compression +",
                                {},
                                {},
                                "in (0, 100 MPa]"},
                               {"stiffness",
                                "pressure/length",
                                "required",
                                "CNS stiffness k_n = d sigma_n / d v",
                                {},
                                {"cns"},
                                "in (0, 1e12 kPa/m]"},
                           }));
  s.push_back(InputSection(
      "protocol", "type",
      {
          {"type", "", "required", "one pull, or two-way cycles", {"monotonic", "cyclic"}},
          // 2 m is more than twice the longest protocol of the thesis programme (R-34-A10:
          // 0.82 m; the test box is 1 m long); a protocol beyond it is taken for a unit slip
          // ("20 m" for "20 mm") or for more cycles than fit the displacement protocol. Its
          // upper bound is also the limit of the protocol's whole travel (see the note).
          {"displacement",
           "length",
           "required",
           "the pull, at least one step",
           {},
           {"monotonic"},
           "in (0, 2 m]"},
          {"amplitude",
           "length",
           "required",
           "cycles 0 -> +A -> -A -> 0, starting with a pull (at least one step when cycles > 0)",
           {},
           {"cyclic"},
           ">= 0"},
          {"cycles",
           "integer",
           "required",
           "0 with a post_cyclic_displacement is a monotonic pull",
           {},
           {"cyclic"},
           "in [0, 1000000]"},
          {"post_cyclic_displacement",
           "length",
           "none",
           "a pull after the cycles",
           {},
           {"cyclic"},
           "in (0, 2 m]"},
      },
      "a protocol travels at most 2 m in all (4 A cycles + the post-cyclic pull, or the monotonic "
      "displacement); more cycles than fit that are an error, as are cycles of zero amplitude."));
  s.push_back(InputSection(
      "measured", "kind",
      {
          {"peak_resistance",
           "force/length",
           "none",
           "peak axial resistance T_1 (first pull)",
           {},
           kPullout,
           "> 0"},
          {"critical_displacement",
           "length",
           "none",
           "displacement u_c at the peak (Audibert-Nyman)",
           {},
           kPullout,
           "in (0, 1 m]"},
          {"peak_displacement",
           "length",
           "none",
           "displacement at the peak T_1 of the first pull",
           {},
           kPullout,
           "in (0, 1 m]"},
          {"residual_resistance",
           "force/length",
           "none",
           "residual resistance",
           {},
           kPullout,
           ">= 0"},
          {"degradation_factor",
           "number",
           "none",
           "T_u/T_1 after the cycles",
           {},
           kPullout,
           "in (0, 10]"},
          {"post_cyclic_factor",
           "number",
           "none",
           "T_p/T_1 of the post-cyclic pull",
           {},
           kPullout,
           "in (0, 10]"},
          {"settlement",
           "length",
           "none",
           "final pipe settlement, down +",
           {},
           kPullout,
           "in [-1 m, 1 m]"},
          {"dgamma",
           "unit weight",
           "none",
           "apparent unit weight of the pipe minus that of the soil (thesis closed form)",
           {},
           kPullout,
           "in [-100, 100] kN/m^3"},
          {"psi_max",
           "angle",
           "none",
           "maximum dilation angle (thesis closed form)",
           {},
           kPullout,
           "in [0, 90) deg"},
          {"peak_shear_stress", "pressure", "none", "peak shear stress", {}, kShear, "> 0"},
          {"peak_friction_angle",
           "angle",
           "none",
           "peak friction angle",
           {},
           kShear,
           "in (0, 90) deg"},
          {"degree_of_saturation", "number", "none", "S_r of the soil", {}, kBoth, "in [0, 1]"},
          {"source", "text", "none", "where the values come from", {}, kBoth},
      }));
  return io::InputSchema(
      "case", "Element-test case files (`kind: pullout`, `kind: direct_shear`)",
      "A pull-out test of a pipe section in a soil box, or an interface direct shear test, e.g. "
      "`cases/thesis/*.yaml`. `aspi run CASE.yaml --out DIR` runs it.",
      std::move(s));
}

}  // namespace

const io::InputSchema& element_case_schema() {
  static const io::InputSchema schema = build();
  return schema;
}

}  // namespace aspi::cases
