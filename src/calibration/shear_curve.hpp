// Direct-shear curves on a common travel grid: DEM means over seeds, model element tests, metrics.
#pragma once

#include <vector>

#include "calibration/calibration_spec.hpp"
#include "calibration/dem_test_store.hpp"
#include "drivers/interface_definition.hpp"

namespace aspi::calibration {

/// A shear curve binned along the travel (cumulative |slip|, so cyclic paths are one axis).
/// Bins are equal in travel; each value is the mean of the samples inside the bin.
struct ShearCurve {
  std::vector<double> travel;        ///< bin centre: cumulative |slip| [m]
  std::vector<double> displacement;  ///< signed slip at the bin centre [m]
  std::vector<double> tau;           ///< shear stress [Pa], resisting the slip +
  std::vector<double> sigma_n;       ///< normal stress [Pa], compression +
  std::vector<double> dilation;      ///< normal opening since shear start [m], dilation +
};

/// Peak and critical state of a (monotonic) curve.
struct CurveMetrics {
  double peak_tau = 0.0;        ///< largest tau [Pa]
  double peak_travel = 0.0;     ///< travel at the peak [m]
  double critical_tau = 0.0;    ///< mean tau over the last fifth of the bins [Pa]
  double max_dilation = 0.0;    ///< largest |v| with its sign [m], dilation +
  double final_dilation = 0.0;  ///< v in the last bin [m]
};

/// Total travel of a test's programme [m]: the displacement, or 4 A cycles for cyclic tests.
double programme_travel(const VirtualTest& t);

/// The test at the model's scale: displacement and amplitude divided by the DEM's length scale
/// f_s, the CNS stiffness multiplied by it (the same stress for the same relative dilation).
VirtualTest model_scale(const VirtualTest& dem_test, double f_s);

/// Mean over the seeds of the DEM curves of one test (`t` at the model's scale, see
/// model_scale), in `points` bins, DEM slips and dilations divided by f_s. For CNL tests the
/// shear stress of each sample is referred to the nominal normal stress (tau sigma_n0 / sigma_n),
/// which removes the servo's small stress error from the comparison with the model's exact CNL.
ShearCurve dem_mean_curve(const std::vector<DemCurve>& seeds, const VirtualTest& t, int points,
                          double f_s = 1.0);

/// The interface model's element test of the same programme (drivers::run_direct_shear, slip
/// increment `step` [m], at the test's suction) in the same bins. Throws std::runtime_error when
/// the driver fails.
ShearCurve model_curve(const drivers::InterfaceDefinition& d, const VirtualTest& t, int points,
                       double step);

CurveMetrics curve_metrics(const ShearCurve& c);

/// Peak and critical friction angles [rad] of the model's CNL direct shear at sigma_n [Pa] over
/// 12 mm of slip (the lab test the angles of docs/theory.md section 10 come from): peak
/// max (tau - c_int)/sigma_n, critical the mean over the last fifth.
struct FrictionAngles {
  double peak = 0.0;
  double critical = 0.0;
};
FrictionAngles model_friction_angles(const drivers::InterfaceDefinition& d, double sigma_n,
                                     double step);

}  // namespace aspi::calibration
