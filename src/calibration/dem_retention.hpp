// The DEM's degree of saturation against suction, and the van Genuchten curve fitted to it.
#pragma once

#include <vector>

#include "calibration/calibration_spec.hpp"
#include "calibration/dem_test_store.hpp"
#include "interface/cns_interface_parameters.hpp"

namespace aspi::calibration {

/// The DEM's degree of saturation at one suction (docs/theory.md section 8: bridge liquid over void
/// volume), the mean over the shear-phase rows of every seed of every test at that suction.
struct SaturationPoint {
  double suction = 0.0;  ///< matric suction s [Pa], > 0
  double S_r = 0.0;      ///< mean degree of saturation [-], in (0, 1]
  double S_r_min = 0.0;  ///< smallest row value [-] (bridges rupture while the band dilates)
  double S_r_max = 0.0;  ///< largest row value [-] (after consolidation, before shearing)
};

/// Van Genuchten (Mualem m = 1 - 1/n) curve fitted to the DEM's points, least squares in ln S_r
/// (the pendular S_r spans decades).
struct RetentionFit {
  std::vector<SaturationPoint> points;  ///< by increasing suction
  interface::RetentionCurve curve;      ///< a [1/Pa], n, m = 1 - 1/n
  double rms_log = 0.0;                 ///< RMS of ln(S_r,model / S_r,DEM) [-]
  double max_relative = 0.0;            ///< largest |S_r,model / S_r,DEM - 1| [-]
};

/// The points of the tests with suction > 0 (`curves[t]`: the seeds of spec.tests[t]). Throws
/// core::InputError naming the test when a curve has no degree of saturation (stored before the
/// column existed, or S_r = 0: no bridge at all).
std::vector<SaturationPoint> dem_saturation(const CalibrationSpec& spec,
                                            const std::vector<std::vector<DemCurve>>& curves);

/// Fits a and n (m = 1 - 1/n) to two or more points; throws std::invalid_argument for fewer.
RetentionFit fit_retention(const std::vector<SaturationPoint>& points);

}  // namespace aspi::calibration
