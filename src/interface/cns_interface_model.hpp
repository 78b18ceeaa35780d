// The state-dependent critical-state interface model under CNS (docs/theory.md section 2).
#pragma once

#include "interface/cns_interface_parameters.hpp"
#include "interface/cns_rate_equations.hpp"
#include "interface/material_point.hpp"

namespace aspi::interface {

/// Bounding-surface interface law in the critical-state family (Liu & Ling; Lashkari; Saberi et
/// al.):
/// - elastic stiffness proportional to (sigma*/p_a)^n_e;
/// - peak ratio M_b = M_c exp(-n_b psi) and phase-transformation ratio M_d = M_c exp(n_d psi) from
///   the state parameter psi = e - e_c of the shear band, whose void ratio follows the plastic
///   opening (de = (1+e) dv_p / t_s); softening follows as the band loosens towards e_c;
/// - a back-stress ratio alpha that follows the slip direction; slip against it (every reversal)
///   contracts the band, and that contraction builds a band memory zeta which lowers the critical
///   void ratio of a cyclically structured band (cyclic densification);
/// - unsaturated: Bishop stress sigma_n + chi_int s with chi_int = S_r^kappa_int, a CSL intercept
///   that rises with desaturation (more dilatant), stiffness through the Bishop stress, and an
///   apparent cohesion c_int.
/// Integration is fully implicit (backward Euler on the rate equations) with the consistent tangent
/// from exact derivatives; slip direction s = sign(du), elastic when the plastic multiplier would
/// be negative.
class CnsInterfaceModel final : public InterfaceModel {
 public:
  explicit CnsInterfaceModel(CnsInterfaceParameters parameters, std::string name = "cns_interface");

  const ModelInfo& info() const override { return info_; }
  PointState initial_state(double sigma_n0, const ExternalState& external) const override;
  IntegrationStatus integrate(StepData& data) const override;

  const CnsInterfaceParameters& parameters() const { return p_; }
  /// The step constants (Bishop shift, attraction, CSL intercept) at a given suction.
  CnsStepConstants constants_at(const ExternalState& external) const;

 private:
  CnsInterfaceParameters p_;
  ModelInfo info_;
};

}  // namespace aspi::interface
