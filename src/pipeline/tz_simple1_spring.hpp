// TzSimple1-type axial soil spring with its cyclic rule (docs/theory.md section 5, OpenSees
// TzSimple1).
#pragma once

#include <vector>

#include "guidelines/tzsimple1.hpp"
#include "pipeline/soil_spring.hpp"

namespace aspi::pipeline {

/// A t-z spring after OpenSees' TzSimple1 (Boulanger et al. 1999): an elastic spring k_e and a
/// plastic spring in series, z = t/k_e + z_p. The plastic spring follows
///   t = d t_ult - (d t_ult - t0) [c z50 / (c z50 + |z_p - z0|)]^n
/// in the loading direction d = +-1, from the origin (z0, t0) of its current branch. Cyclic rule:
/// at every load reversal the origin moves to the plastic displacement and resistance there, so
/// unloading starts at the (stiff) tangent n |d t_ult - t0|/(c z50) in series with k_e and heads
/// for the ultimate resistance of the other side; from rest (z0 = t0 = 0) it is the monotonic
/// backbone of guidelines::tzsimple1_t. The direction of a trial is that of z - z_committed, so a
/// Newton iteration always integrates from the committed state. No dashpot (quasi-static).
class TzSimple1Spring final : public SoilSpring {
 public:
  /// @param backbone type (1 or 2), t_ult (N/m) > 0 and z50 (m) > 0
  explicit TzSimple1Spring(const guidelines::TzSimple1Backbone& backbone);
  bool trial(double z, std::string& why) override;
  void update() override { c_ = t_; }
  void revert() override { t_ = c_; }
  double resistance() const override { return t_.t; }  ///< t (N/m), same sign as the slip
  double tangent() const override { return t_.k; }     ///< dt/dz (N/m^2)
  void save_state(std::vector<double>& out) const override;
  void restore_state(const double*& in) override;
  double plastic_displacement() const { return c_.z_p; }  ///< committed z_p (m)
  double initial_tangent() const;                         ///< k at rest (N/m^2)

 private:
  /// One state of the spring (committed or trial).
  struct State {
    double z = 0.0;    ///< total displacement (m)
    double z_p = 0.0;  ///< plastic displacement (m)
    double t = 0.0;    ///< resistance (N/m)
    double z0 = 0.0;   ///< plastic displacement at the origin of the branch (m)
    double t0 = 0.0;   ///< resistance at the origin of the branch (N/m)
    double dir = 0.0;  ///< loading direction of the branch: +1, -1, 0 at rest
    double k = 0.0;    ///< tangent dt/dz (N/m^2)
  };
  double t_ult_, zr_, n_, k_e_;  // ultimate (N/m), c z50 (m), exponent (-), elastic (N/m^2)
  State c_, t_;                  // committed and trial
};

}  // namespace aspi::pipeline
