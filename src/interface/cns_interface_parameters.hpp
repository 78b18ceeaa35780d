// Parameters of the critical-state CNS interface model (docs/theory.md section 2).
#pragma once

#include <string>

namespace aspi::interface {

/// Van Genuchten water-retention curve as the interface model needs it (docs/theory.md section 1).
struct RetentionCurve {
  double a = 0.0;                                     ///< a_vG (1/Pa); 0 means "always saturated"
  double n = 2.0;                                     ///< n_vG (-)
  double m = 0.5;                                     ///< m_vG (-)
  double degree_of_saturation(double suction) const;  ///< S_r(s), s in Pa
};

/// All constants of the model. Stresses in Pa, lengths in m; ratios dimensionless.
struct CnsInterfaceParameters {
  // --- friction of the surface -----------------------------------------------------------------
  double M_c = 0.66;   ///< critical-state stress ratio tan(delta_cs) of the surface (-)
  double n_b = 1.0;    ///< peak (bounding) ratio sensitivity: M_b = M_c exp(-n_b psi) (-)
  double n_d = 2.0;    ///< phase-transformation sensitivity: M_d = M_c exp(n_d psi) (-)
  double c_int = 0.0;  ///< apparent interface cohesion c_int' at critical state (Pa)
  // --- elasticity: K = k_ref (sigma*/p_a)^n_e
  // -----------------------------------------------------
  double k_t = 2e8;  ///< elastic shear stiffness at p_a (Pa/m)
  double k_n = 4e8;  ///< elastic normal stiffness of the band at p_a (Pa/m)
  double n_e = 0.5;  ///< stiffness exponent (-)
  // --- plasticity ------------------------------------------------------------------------------
  double h = 2000.0;  ///< plastic modulus factor: K_p = h sigma* (M_b - s eta) (1/m)
  double A_d = 0.5;   ///< dilatancy: dv_p/dlambda = A_d (s eta - M_d)/M_c (-)
  // --- critical state of the shear band: e_c = e_Gamma - lambda_c (sigma*/p_a)^xi
  // -------------------
  double e_Gamma = 0.78;   ///< critical void ratio at zero stress (-)
  double lambda_c = 0.02;  ///< CSL slope (-)
  double xi = 0.7;         ///< CSL exponent (-)
  double t_s = 3.75e-3;    ///< shear-band thickness: de = (1 + e) dv_p / t_s (m)
  double e_0 = 0.567;      ///< band void ratio at placement (-)
  double e_min = 0.526;    ///< densest packing: contraction fades as e approaches it (-)
  // --- cyclic memory
  // ------------------------------------------------------------------------------
  double c_alpha = 500.0;  ///< back-stress rate: dalpha = c_alpha (s M_c - alpha) dlambda (1/m)
  double A_z = 0.3;        ///< contraction while slip opposes the back-stress:
                           ///< dv_p/dlambda -= A_z <-s alpha>/M_c (-)
  double c_zeta = 50.0;  ///< band-memory rate: dzeta = c_zeta (1 - zeta) A_z <-s alpha>/M_c f_room
                         ///< f_formed dlambda (1/m),
                         ///< f_formed = clamp(1 + psi/psi_formed, 0, 1)
  double psi_formed =
      0.05;              ///< how close to critical (psi > -psi_formed) a band counts as formed (-)
  double de_zeta = 0.1;  ///< critical void ratio lost by a fully cyclically structured band (-)
  // --- unsaturated -------------------------------------------------------------------------------
  RetentionCurve swrc;      ///< S_r(s) of the soil at the interface
  double kappa_int = 1.0;   ///< chi_int = S_r^kappa_int (-)
  double de_Gamma_s = 0.0;  ///< CSL rise with desaturation: e_Gamma + de_Gamma_s (1 - S_r) (-)
  // Capillary bridges beyond the Bishop shift (docs/theory.md section 2: cohesion and
  // suction-dependent constants), calibrated on the pendular DEM (cases/calibration/
  // dem_rough_pendular.yaml). All vanish at S_r = 1, i.e. in saturated and in dry (s = 0) soil.
  /// Capillary cohesion, c_int + c_s (1 - S_r) (Pa). A pendular bridge between touching grains
  /// pulls with about 2 pi R gamma_t whatever its volume, so this part of the suction's strength
  /// stays as the bridges shrink at high suction, while chi_int s fades with S_r.
  double c_s = 0.0;
  /// Bridges stiffen the band's hardening: h_hat (1 + h_b (1 - S_r)) (-).
  double h_b = 0.0;
  /// The band thickens as the bridges shrink: t_s S_r^(-t_b) (-). Thinner bridges bind fewer
  /// grains into the moving block, the shear zone spreads, and the band loosens more slowly
  /// per unit of opening: a lower, broader peak and a longer dilation at high suction.
  double t_b = 0.0;

  /// Throws std::invalid_argument naming the first parameter out of its physical range.
  void validate() const;
};

}  // namespace aspi::interface
