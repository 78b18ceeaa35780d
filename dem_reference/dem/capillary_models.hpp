// Capillary slot variants: none, constant-volume closed forms (Willett, Rabinovich), and
// suction-controlled Laplace-Young bridges (docs/theory.md section 8).
#pragma once

#include <memory>

#include "dem/contact_slots.hpp"
#include "dem/laplace_young.hpp"

namespace aspi::dem {

/// No liquid bridges.
class CapillaryNone final : public CapillaryModel {
 public:
  std::string name() const override { return "none"; }
  bool active() const override { return false; }
  double rupture_distance(double, double) const override { return 0.0; }
  double force(const ContactGeometry&, const PairParams&, double*) const override { return 0.0; }
};  // class CapillaryNone

/// Constant-volume bridge with a closed-form force law. History: one value, 1 while the bridge
/// exists. A bridge forms at contact (d_creation = 0) and ruptures at S_c (Lian). Against a wall
/// the bridge is the mirror pair's: radius ratio 1, gap 2 d, the wall holding half the volume.
/// The surface tension is the pair's (materials' mean), so gamma_t can scale per zone.
class CapillaryClosedForm final : public CapillaryModel {
 public:
  enum class Law { willett, rabinovich };
  /// volume [m^3] liquid per bridge, theta [rad] contact angle.
  CapillaryClosedForm(Law law, double volume, double theta);
  std::string name() const override;
  int history_size() const override { return 1; }
  double rupture_distance(double r_a, double r_b) const override;
  double force(const ContactGeometry& g, const PairParams& p, double* history) const override;
  double bridge_volume(const ContactGeometry& g, const PairParams&) const override {
    return g.wall ? 0.5 * volume_ : volume_;
  }

 private:
  Law law_;
  double volume_;  ///< [m^3]
  double theta_;   ///< [rad]
  double s_c_;     ///< [m] rupture gap between spheres
};                 // class CapillaryClosedForm

/// Suction-controlled bridge (docs/theory.md section 8): the suction s is imposed, the bridge's
/// shape, volume and force follow from the Laplace-Young tables of radius ratio 1 (computed once
/// per contact angle), F = gamma_t R F*(s R / gamma_t, gap / R). Unequal spheres use the
/// Derjaguin radius R = 2 r_a r_b / (r_a + r_b) (exact for ratio 1); against a wall the mirror
/// pair (R = r_a, gap 2 d, the wall's bridge holding half its volume). Created at contact,
/// ruptured beyond the largest gap with a solution; overlapping pairs feel the force at contact.
/// History: one value, 1 while the bridge exists. gamma_t is the pair's (the materials' mean).
class CapillaryLaplaceYoung final : public CapillaryModel {
 public:
  /// suction [Pa] > 0, theta [rad] contact angle in [0, 90) deg.
  CapillaryLaplaceYoung(double suction, double theta);
  std::string name() const override { return "laplace_young"; }
  int history_size() const override { return 1; }
  /// Without gamma_t: the range for gamma_t = 0.073 N/m (water); the engine calls the 3-arg one.
  double rupture_distance(double r_a, double r_b) const override {
    return rupture_distance(r_a, r_b, 0.073);
  }
  double rupture_distance(double r_a, double r_b, double gamma_t) const override;
  double force(const ContactGeometry& g, const PairParams& p, double* history) const override;
  double bridge_volume(const ContactGeometry& g, const PairParams& p) const override;
  double suction() const { return suction_; }  ///< [Pa]

 private:
  double suction_;  ///< [Pa] u_a - u_w
  double theta_;    ///< [rad]
  std::shared_ptr<const LaplaceYoungTable> table_;
};  // class CapillaryLaplaceYoung

}  // namespace aspi::dem
