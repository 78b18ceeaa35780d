// Uniaxial elastic-plastic steel for pipe fibres: elastic, bilinear kinematic, Ramberg-Osgood
// with Masing branches (Ramberg & Osgood 1943, Masing 1926), with a small committed/trial state.
#pragma once

namespace aspi::pipeline {

/// State of one steel fibre (six doubles so that save/restore and flat storage stay trivial).
/// Strains are the fibre's effective mechanical strain eps (m/m, tension +): total axial strain
/// minus the free strain alpha dT - nu sigma_h / E, so that an elastic fibre has sigma = E eps.
struct FibreState {
  double eps = 0.0;      ///< effective mechanical strain (m/m), tension +
  double sigma = 0.0;    ///< axial stress (Pa), tension +
  double eps_r = 0.0;    ///< bilinear: plastic strain (m/m); Ramberg-Osgood: last reversal strain
  double sigma_r = 0.0;  ///< Ramberg-Osgood: stress at the last reversal (Pa)
  /// Ramberg-Osgood loading mode: 0 virgin, +-2 on the backbone loading up/down, +-1 on a
  /// Masing branch loading up/down.
  double mode = 0.0;
  double sigma_env = 0.0;  ///< Ramberg-Osgood: largest |sigma| reached on the backbone (Pa)
};

/// Steel grade and uniaxial law. Grade conventions (API 5L / DNV-ST-F101 practice):
/// - `sigma_y` (SMYS) is the stress at 0.5 % total strain.
/// - Ramberg-Osgood backbone: eps = sigma/E + K (|sigma|/sigma_y)^n sign(sigma) with
///   K = 0.005 - sigma_y/E, so that eps = 0.005 at sigma = sigma_y; `n` is the exponent.
///   Unloading/reloading from a reversal point (eps_r, sigma_r) follows the Masing branch, the
///   backbone scaled by 2: (eps - eps_r)/2 = g((sigma - sigma_r)/2), g the backbone strain.
///   A branch that reaches the largest stress met on the backbone (sigma_env) rejoins the
///   backbone (the simplest memory rule: symmetric strain cycles close exactly, nested
///   sub-cycles inside a branch are not remembered).
/// - Bilinear with linear kinematic hardening: elastic E up to sigma_y, then the tangent
///   E_t = (sigma_u - sigma_y) / (eps_u - sigma_y/E), i.e. the ultimate strength `sigma_u` is
///   reached at the uniform (total) strain `eps_u` on monotonic loading. The elastic range
///   translates with the plastic strain (Bauschinger effect), its width stays 2 sigma_y.
/// Internal pressure (hoop stress sigma_h, Pa) shrinks and shifts the axial elastic range by
/// the plane-stress von Mises ellipse: axial yield sigma_h/2 +- sqrt(sigma_y^2 - 3 sigma_h^2/4);
/// the Ramberg-Osgood backbone is shifted by sigma_h/2 and its sigma_y replaced by that radius.
struct SteelLaw {
  enum class Kind { elastic, bilinear, ramberg_osgood };
  Kind kind = Kind::elastic;
  double E = 207e9;        ///< Young's modulus (Pa)
  double sigma_y = 448e6;  ///< yield strength at 0.5 % total strain (Pa), X65 SMYS default
  double sigma_u = 531e6;  ///< ultimate tensile strength (Pa)
  double eps_u = 0.05;     ///< bilinear: total strain at which sigma_u is reached (m/m)
  double n = 20.0;         ///< Ramberg-Osgood exponent (-)

  /// Throws std::invalid_argument naming the bad value (sigma_u >= sigma_y, eps_u >
  /// sigma_y/E, n > 1, sigma_y > E (0.005 - ...) positive K).
  void validate() const;
  bool elastic() const { return kind == Kind::elastic; }
  double hardening_tangent() const;                    ///< bilinear E_t (Pa)
  double ro_K() const { return 0.005 - sigma_y / E; }  ///< Ramberg-Osgood K (m/m)

  /// Trial stress at effective strain eps from the committed state c, hoop stress sigma_h (Pa).
  /// Writes the trial state t and the consistent tangent d sigma / d eps (Pa); returns sigma.
  double stress(const FibreState& c, double eps, double sigma_h, FibreState& t,
                double& tangent) const;

  /// Ramberg-Osgood backbone (sigma_h = 0): stress for strain eps and its tangent (Newton on the
  /// strain equation with bisection safeguard; exact to round-off).
  double ro_backbone(double eps, double& tangent) const {
    return ro_curve(eps, 0.0, sigma_y, tangent);
  }

 private:
  /// Shifted backbone: sigma - c0 = s with eps - c0/E = s/E + K sign(s) |s/r|^n.
  double ro_curve(double eps, double c0, double r, double& tangent) const;
};

}  // namespace aspi::pipeline
