// Validate: the calibrated rough-interface models against the stored DEM curves and the thesis
// pull-out programme. Uses stored DEM curves only; never runs the DEM.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "calibration/calibration_run.hpp"
#include "calibration/dem_test_store.hpp"
#include "cases/calibration_spec_reader.hpp"
#include "cases/case_file.hpp"
#include "cases/case_setup.hpp"
#include "cases/model_file.hpp"
#include "drivers/pullout.hpp"
#include "drivers/pullout_metrics.hpp"
#include "interface/cns_interface_model.hpp"
#include "io/input_node.hpp"

namespace {

using namespace aspi;
namespace fs = std::filesystem;

const fs::path kRoot(ASPI_SOURCE_DIR);
const fs::path kStore = kRoot / "dem_reference" / "results" / "calibration";

/// A spec, its stored DEM curves and its written model, evaluated once per binary.
struct Calibrated {
  calibration::CalibrationSpec spec;
  drivers::InterfaceDefinition model;
  std::vector<calibration::TestOutcome> tests;
};

const Calibrated& calibrated(const std::string& spec_name) {
  static std::map<std::string, Calibrated> cache;
  auto it = cache.find(spec_name);
  if (it != cache.end()) return it->second;
  Calibrated c;
  fs::path file;  // the spec, in whichever folder of the shipped specs holds it
  for (const fs::path& dir : cases::calibration_spec_folders(kRoot))
    if (fs::exists(dir / spec_name)) file = dir / spec_name;
  if (file.empty()) throw std::runtime_error("no calibration spec " + spec_name);
  c.spec = cases::read_calibration_spec(file, kStore);
  const calibration::DemTestStore store(c.spec.store, "test");
  const auto curves = calibration::dem_curves(c.spec, store, /*run_missing=*/false, 1, nullptr);
  c.model = cases::read_interface_model(io::InputNode::load_file(c.spec.model_out));
  c.tests = calibration::evaluate_tests(c.spec, curves, c.spec.start, c.model);
  return cache.emplace(spec_name, std::move(c)).first->second;
}

double rel(double model, double dem) { return (model - dem) / dem; }

/// A calibration spec whose model must reproduce its DEM curves, and the test's name for it.
struct DemFittedSet {
  const char* label;
  const char* spec;
};

// A model fitted to the DEM curves at the DEM's own scale (levels included) reproduces every
// stored monotonic DEM curve of its spec: peak and critical (last-fifth mean) shear stress within
// 10 %, the largest dilation of the same sign and within 25 % of the DEM's (the DEM mean of three
// seeds scatters by about 10 % in its dilation; 25 % asks the model for the DEM's dilation, not
// just its sign). The the thesis box, the lab-first boxes (whose full-size boxes reproduce the
// lab angles) for the rough and the smooth pipe, and the full-size lab-first rough box itself
// (with the thesis's rolling stiffness, and with a quarter of it).
class CalibrationDemOnly : public ::testing::TestWithParam<DemFittedSet> {};

TEST_P(CalibrationDemOnly, ReproducesTheStoredDemCurves) {
  const Calibrated& c = calibrated(GetParam().spec);
  for (const auto& t : c.tests) {
    if (t.test.cycles > 0 || t.test.weight == 0.0) continue;
    const auto& d = t.dem_metrics;
    const auto& m = t.fitted_metrics;
    std::printf(
        "%s: peak %.2f vs DEM %.2f kPa (%+.1f %%), critical %.2f vs %.2f kPa (%+.1f %%), "
        "max dilation %.3f vs %.3f mm (%+.1f %%)\n",
        t.test.name.c_str(), m.peak_tau * 1e-3, d.peak_tau * 1e-3,
        100 * rel(m.peak_tau, d.peak_tau), m.critical_tau * 1e-3, d.critical_tau * 1e-3,
        100 * rel(m.critical_tau, d.critical_tau), m.max_dilation * 1e3, d.max_dilation * 1e3,
        100 * rel(m.max_dilation, d.max_dilation));
    EXPECT_LT(std::abs(rel(m.peak_tau, d.peak_tau)), 0.10) << t.test.name;
    EXPECT_LT(std::abs(rel(m.critical_tau, d.critical_tau)), 0.10) << t.test.name;
    EXPECT_GT(m.max_dilation * d.max_dilation, 0.0) << t.test.name << ": sign of dilation";
    EXPECT_LT(std::abs(rel(m.max_dilation, d.max_dilation)), 0.25) << t.test.name;
  }
}

INSTANTIATE_TEST_SUITE_P(
    DemFittedSets, CalibrationDemOnly,
    ::testing::Values(
        DemFittedSet{"ScienceBox", "fujian_sand_rough.yaml"},
        DemFittedSet{"LabFirstBox", "fujian_sand_rough_dem_labfirst.yaml"},
        DemFittedSet{"LabFirstSmoothBox", "fujian_sand_smooth_dem_labfirst.yaml"},
        DemFittedSet{"LabFirstFullBox", "fujian_sand_rough_dem_labfirst_full.yaml"},
        // The same set with its cyclic memory fitted to two cyclic pull-outs (it
        // passes the thesis programme but for the rough/smooth ratios, see
        // dem_reference/results/calibration_studies/README.md): those constants leave the
        // monotonic curves alone.
        DemFittedSet{"LabFirstFullBoxPullouts", "fujian_sand_rough_labfirst_full_pullouts.yaml"},
        // The full box with a quarter of the thesis's rolling stiffness, and the
        // same with its cyclic memory fitted to the two cyclic pull-outs.
        DemFittedSet{"SoftRollFullBox", "fujian_sand_rough_dem_softroll_full.yaml"},
        DemFittedSet{"SoftRollFullBoxPullouts", "fujian_sand_rough_softroll_full_pullouts.yaml"},
        // The full rough box and the smooth box with CNS tests at the pull-out's confinement.
        DemFittedSet{"LabFirstFullBoxPipeCns", "fujian_sand_rough_dem_labfirst_full_pipecns.yaml"},
        DemFittedSet{"LabFirstSmoothBoxPipeCns", "fujian_sand_smooth_dem_labfirst_pipecns.yaml"}),
    [](const ::testing::TestParamInfo<DemFittedSet>& i) { return std::string(i.param.label); });

// The interface abstraction at the pull-out's own confinement. Each spec adds to its box's matrix
// three CNS tests at the initial mean contact pressure (1 + K0)/2 sigma_c and the cavity stiffness
// 4G/D that aspi's pull-out section gives the thesis cases at 17, 34 and 50 kPa, so pi D times the
// DEM's peak shear stress there is the DEM's own estimate of a uniform section's pull-out peak
// (the fitted model meets those DEM curves within 10 %, CalibrationDemOnly above). Here the thesis
// case's whole pipe section (five points of the geostatic pressure distribution, the pipe's
// vertical equilibrium) must give, over the DEM test's travel, the peak of the same model's element
// test at the mean within 5 % (the section is linear in pressure but for the pressure dependence of
// dilation and strength). The DEM's and the measured peaks are printed beside it: how far the DEM
// itself is from the pull-out tests is a fact about the DEM, not a check of aspi.
struct PipeConfinementSet {
  const char* label;
  const char* spec;
  const char* surface;  ///< thesis case stem: pullout_<surface>_<kPa>
};

class PulloutAtTheDemConfinement : public ::testing::TestWithParam<PipeConfinementSet> {};

TEST_P(PulloutAtTheDemConfinement, SectionMatchesAUniformSectionOfTheDemTest) {
  const Calibrated& c = calibrated(GetParam().spec);
  const std::string surface = GetParam().surface;
  auto thesis_case = [](const std::string& surface, int kPa) {
    return cases::read_case_file(kRoot / "cases" / "thesis" /
                                 ("pullout_" + surface + "_" + std::to_string(kPa) + ".yaml"));
  };
  for (const int kPa : {17, 34, 50}) {
    const std::string name = "pipe_" + std::to_string(kPa);
    const calibration::TestOutcome* t = nullptr;
    for (const auto& o : c.tests)
      if (o.test.name == name) t = &o;
    ASSERT_NE(t, nullptr) << GetParam().spec << " has no test " << name;
    cases::CaseDefinition pullout = thesis_case(surface, kPa);
    // The measured rough peak of the case file (the smooth cases leave theirs out: the thesis gives
    // the smooth peak only as a fraction of the rough one).
    const std::optional<double> T_rough =
        (surface == "rough" ? pullout : thesis_case("rough", kPa)).measured.peak_resistance;
    ASSERT_TRUE(T_rough.has_value()) << "pullout_rough_" << kPa << " has no measured peak";
    pullout.interface = c.model;
    const drivers::PulloutSetup setup = cases::make_pullout_setup(pullout);
    // The spec's test is at this case's confinement (to the 3 digits it is written with).
    const double sigma_i = 0.5 * (1.0 + setup.section.K0) * setup.section.sigma_c;
    EXPECT_NEAR(t->test.sigma_n / sigma_i, 1.0, 0.005) << name << ": initial contact pressure";
    EXPECT_NEAR(t->test.k_cns / setup.section.k_cns, 1.0, 0.005) << name << ": 4G/D";
    const interface::CnsInterfaceModel model(c.model.parameters);
    const auto history = drivers::run_pullout(model, setup);
    double T_travel = 0.0;  // the section's peak within the DEM test's travel (N/m)
    for (const auto& r : history)
      if (r.u <= t->test.displacement * (1.0 + 1e-9)) T_travel = std::max(T_travel, r.T);
    const double T_pull = drivers::pullout_metrics(history, setup.protocol).peak_resistance;
    const double D = setup.section.D;
    const double T_point = M_PI * D * t->fitted_metrics.peak_tau;
    const double T_dem = M_PI * D * t->dem_metrics.peak_tau;
    const double T_lab = surface == "rough" ? *T_rough : *T_rough / 2.775;
    std::printf(
        "%s-%d: section %.3f kN/m within %.0f mm (%.3f over the pull-out), uniform %.3f "
        "(%+.1f %%); DEM %.3f; measured %.2f%s (DEM %+.1f %%)\n",
        surface.c_str(), kPa, T_travel * 1e-3, t->test.displacement * 1e3, T_pull * 1e-3,
        T_point * 1e-3, 100 * rel(T_travel, T_point), T_dem * 1e-3, T_lab * 1e-3,
        surface == "rough" ? "" : " (rough / 2.775)", 100 * rel(T_dem, T_lab));
    EXPECT_LT(std::abs(rel(T_travel, T_point)), 0.05) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(
    LabFirstBoxes, PulloutAtTheDemConfinement,
    ::testing::Values(
        PipeConfinementSet{"Rough", "fujian_sand_rough_dem_labfirst_full_pipecns.yaml", "rough"},
        PipeConfinementSet{"Smooth", "fujian_sand_smooth_dem_labfirst_pipecns.yaml", "smooth"}),
    [](const ::testing::TestParamInfo<PipeConfinementSet>& i) {
      return std::string(i.param.label);
    });

// The lab-friction, DEM-shape set reproduces the lab targets it was given (docs/theory.md section
// 10: peak 37.9 and critical 33.5 deg at 34 kPa) within 0.5 deg in its CNL element test (weight 50
// each: the lab fixes the level).
TEST(CalibrationRoughDemShape, ReproducesTheLabFrictionAngles) {
  const Calibrated& c = calibrated("fujian_sand_rough_lab.yaml");
  for (const auto& l : c.spec.fit.lab_targets) {
    const auto a = calibration::model_friction_angles(c.model, l.sigma_n, c.spec.fit.model_step);
    const double v = l.quantity == "peak_friction_angle" ? a.peak : a.critical;
    std::printf("%s at %.0f kPa: %.2f deg (lab %.2f)\n", l.quantity.c_str(), l.sigma_n * 1e-3,
                v * 180 / M_PI, l.value * 180 / M_PI);
    EXPECT_NEAR(v * 180 / M_PI, l.value * 180 / M_PI, 0.5) << l.quantity;
  }
}

// The model file's provenance names every DEM curve it was fitted to, so model and store agree.
TEST(CalibrationRoughDem, ModelFileNamesItsDemCurves) {
  for (const char* name :
       {"fujian_sand_rough.yaml", "fujian_sand_rough_lab.yaml", "fujian_sand_rough_programme.yaml",
        "fujian_sand_rough_dem_labfirst.yaml", "fujian_sand_rough_labfirst_pullouts.yaml",
        "fujian_sand_smooth_dem_labfirst.yaml", "dem_rough_labfirst_cyclic.yaml",
        "fujian_sand_rough_dem_labfirst_full.yaml", "fujian_sand_rough_labfirst_full_pullouts.yaml",
        "dem_smooth_labfirst_cyclic.yaml", "fujian_sand_rough_dem_softroll_full.yaml",
        "fujian_sand_rough_softroll_full_pullouts.yaml",
        "fujian_sand_rough_dem_labfirst_full_pipecns.yaml",
        "fujian_sand_smooth_dem_labfirst_pipecns.yaml"}) {
    const Calibrated& c = calibrated(name);
    const std::string provenance = io::InputNode::load_file(c.spec.model_out).text("provenance");
    for (const auto& t : c.tests)
      for (const auto& d : t.dem)
        EXPECT_NE(provenance.find(d.hash), std::string::npos) << name << ": " << d.label;
  }
}

}  // namespace
