// A calibration spec as read (cases/calibration_spec_reader): start model, DEM micro-parameters,
// test matrix, fit setup; and the DEM input of one of its tests.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "calibration/pullout_target.hpp"
#include "dem/direct_shear.hpp"
#include "drivers/interface_definition.hpp"

namespace aspi::calibration {

/// One virtual direct-shear test of the matrix; run once per seed of the spec.
struct VirtualTest {
  std::string name;           ///< unique within the spec ("cnl_34")
  double sigma_n = 34e3;      ///< initial (CNS) or constant (CNL) normal stress [Pa], compression +
  bool cns = false;           ///< constant normal stiffness instead of constant load
  double k_cns = 0.0;         ///< CNS stiffness d sigma_n / d v [Pa/m], dilation + raises sigma_n
  double roughness = 0.0;     ///< requested DEM roughness R_n = R_max / d50 [-]
  double suction = 0.0;       ///< matric suction s = u_a - u_w [Pa], >= 0 (0: dry; > 0: the DEM
                              ///< has suction-controlled Laplace-Young bridges, pendular regime)
  double displacement = 0.0;  ///< monotonic shear displacement [m]
  int cycles = 0;             ///< two-way cycles (0: monotonic)
  double amplitude = 0.0;     ///< cyclic displacement amplitude [m]
  double weight = 1.0;        ///< weight of this test's curves in the fit [-]
};

/// A model parameter the fit adjusts, with its bounds and starting point (SI).
struct FitParameter {
  std::string name;    ///< one of fittable_parameters()
  double start = 0.0;  ///< starting value (SI; angles in rad)
  double lo = 0.0;     ///< lower bound (SI)
  double hi = 0.0;     ///< upper bound (SI)
};

/// How one kind of curve enters the residual vector.
struct CurveWeight {
  double weight = 1.0;  ///< relative weight [-]; 0 leaves the curve out
  /// Shear stress only: compare shapes, not levels: the model's tau is scaled by the ratio of the
  /// DEM's critical (last-fifth mean) tau to its own before the comparison. For DEM
  /// micro-parameters that are not calibrated to the lab's friction (the lab fixes the level
  /// through delta_cs and lab targets, the DEM the mobilisation, softening and dilation).
  bool shape_only = false;
};

/// A lab datum (docs/theory.md section 10) the fitted model must also reproduce, in its own CNL
/// element test at `sigma_n`.
struct LabTarget {
  std::string quantity;   ///< "peak_friction_angle" or "critical_friction_angle"
  double sigma_n = 34e3;  ///< normal stress of the CNL test [Pa]
  double value = 0.0;     ///< measured angle [rad]
  double weight = 1.0;    ///< weight against one whole DEM curve [-]
  std::string source;
};

struct FitSettings {
  std::vector<FitParameter> parameters;
  CurveWeight shear_stress{1.0};   ///< tau vs travel, normalised by the DEM curve's peak |tau|
  CurveWeight dilation{0.5};       ///< v vs travel, normalised by the DEM curve's peak |v|
  CurveWeight normal_stress{0.5};  ///< sigma_n vs travel (CNS tests only), by its peak
  std::vector<LabTarget> lab_targets;
  std::vector<PulloutTarget> pullout_targets;  ///< measured pull-outs (docs/theory.md section 10)
  /// Where the model's van Genuchten S_r(s) comes from: "start_model" (kept), or "dem": fitted
  /// (Mualem m = 1 - 1/n, least squares in ln S_r) to the DEM's own degree of saturation of the
  /// tests with suction (mean over each test's shear phase and seeds) before the curve fit.
  std::string retention = "start_model";
  int points = 60;            ///< bins per curve along the travel [-]
  int starts = 3;             ///< starting points (the spec's start and starts-1 spread ones)
  int max_iterations = 60;    ///< trust-region iterations per start
  double model_step = 10e-6;  ///< slip increment of the model's element tests [m]
};

/// Liquid bridges of the tests with suction (docs/theory.md section 8): suction-controlled
/// Laplace-Young bridges (pendular regime), created at contact and ruptured where no solution
/// exists. By the scaling law the DEM's surface tension is the prototype liquid's times f_s, so
/// the capillary stress and the degree of saturation are the prototype soil's.
struct CapillarySettings {
  double surface_tension = 0.073;  ///< gamma_t of the prototype's liquid [N/m] (water)
  double contact_angle = 0.0;      ///< liquid-solid contact angle theta [rad], in [0, 90) deg
  /// Particle-size scale of the DEM against the prototype whose capillarity it stands for [-];
  /// <= 0 until read: cases::read_calibration_spec sets it to length_scale unless the spec gives
  /// it.
  double f_s = 0.0;
  /// gamma_t given to the DEM's particles and surface spheres [N/m]: surface_tension * f_s.
  double dem_surface_tension() const { return surface_tension * f_s; }
};

/// The DEM side of the spec: everything of dem::DirectShearSpec except what a test sets.
struct DemSettings {
  dem::DirectShearSpec base;  ///< specimen, materials, sphere diameter, velocity, numerics
  std::vector<std::uint64_t> seeds{1};
  long history_every = 500;  ///< steps between recorded rows
  /// Particle-size scale f_s of the DEM soil against the model's soil [-]: DEM lengths (slip,
  /// dilation) are divided by it before they meet the model (geometric similarity: slip to peak,
  /// band thickness and dilation scale with d50; stresses do not). 1: no scaling.
  double length_scale = 1.0;
  CapillarySettings capillary;  ///< used by the tests with suction > 0 only
};

struct CalibrationSpec {
  std::filesystem::path file;  ///< the spec file
  std::string name;            ///< model name: the output is <name>.yaml
  std::string title;
  std::filesystem::path start_model;   ///< interface model file the fit starts from
  drivers::InterfaceDefinition start;  ///< its contents, read
  std::filesystem::path model_out;     ///< where to write the model ("" = DIR/<name>.yaml)
  std::filesystem::path store;  ///< DEM result store (default dem_reference/results/calibration)
  DemSettings dem;
  std::vector<VirtualTest> tests;
  FitSettings fit;
};

/// Names of the model parameters a spec may fit: delta_cs (rad, sets M_c = tan delta_cs), n_b,
/// n_d, A_d, h_hat (-), band_thickness (t_s, m; h_hat kept), k_t, k_n (Pa/m), c_alpha, c_zeta
/// (1/m), A_z, de_zeta, psi_formed (-), c_int (apparent cohesion, Pa); for suction, kappa_int
/// (chi_int = S_r^kappa_int), de_Gamma_s (CSL rise e_Gamma + de_Gamma_s (1 - S_r)), h_b and t_b
/// (-), and c_s (Pa) (CnsInterfaceParameters).
const std::vector<std::string>& fittable_parameters();

/// The DEM input of test `t` with seed `seed` (base + the test's loading). A test with suction
/// s > 0 gets the laplace_young capillary slot at s, the spec's contact angle, and the DEM
/// surface tension (CapillarySettings::dem_surface_tension) on the soil and the surface; a dry
/// test keeps the base materials and no capillary slot, so its content hash does not change.
dem::DirectShearSpec dem_spec_of(const CalibrationSpec& spec, const VirtualTest& t,
                                 std::uint64_t seed);

}  // namespace aspi::calibration
