// The DEM contact law: four fixed slots composed in a fixed order, built from one registry table.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dem/contact_slots.hpp"

namespace aspi::dem {

/// Which variant fills each slot, and the variants' options (SI values, angles in rad).
struct ContactLawSpec {
  std::string normal = "linear";          ///< linear | linear_dashpot
  std::string tangential = "coulomb";     ///< none | coulomb
  std::string rolling = "none";           ///< none | epp
  std::string capillary = "none";         ///< none | willett | rabinovich | laplace_young
  std::map<std::string, double> options;  ///< clip_tension, bridge_volume [m^3], contact_angle
                                          ///< [rad], suction [Pa]
};                                        // struct ContactLawSpec

/// Sets the capillary slot of `law` to `model` (`none` leaves it off) with its options:
/// laplace_young is suction-controlled (suction [Pa]), the closed forms volume-controlled
/// (bridge_volume [m^3]); contact_angle [rad] for all.
void set_capillary(ContactLawSpec& law, const std::string& model, double contact_angle,
                   double suction, double bridge_volume);

/// One row of the registry: slot, variant name, the options it reads.
struct RegistryEntry {
  std::string slot;
  std::string name;
  std::vector<std::string> options;
};  // struct RegistryEntry

/// The registry table (every slot variant the engine knows).
const std::vector<RegistryEntry>& contact_registry();

/// Evaluation order (fixed, documented): 1 capillary (bridge state and attraction), 2 normal,
/// 3 tangential (Coulomb limit on f_n + f_cap), 4 rolling (limit on f_n + f_cap). The per-contact
/// history is one flat slice [normal | tangential | rolling | capillary].
class ContactLaw {
 public:
  /// Throws std::invalid_argument for an unknown variant or option, or a bad option value.
  explicit ContactLaw(const ContactLawSpec& spec);

  /// Which variant fills each slot and where its history slice starts (read by the templated
  /// kernel in contact_kernel.hpp).
  struct Layout {
    bool dashpot = false;       ///< normal: linear_dashpot (else linear)
    bool clip_tension = false;  ///< linear_dashpot option
    bool tangential = false;    ///< tangential: coulomb (else none)
    bool rolling = false;       ///< rolling: epp (else none)
    bool capillary = false;     ///< capillary: a bridge model (else none)
    int off_t = 0;              ///< history offset of the tangential slice
    int off_r = 0;              ///< history offset of the rolling slice
    int off_c = 0;              ///< history offset of the capillary slice
  };                            // struct Layout

  int history_size() const { return stride_; }
  const Layout& layout() const { return layout_; }
  const CapillaryModel& capillary() const { return *capillary_; }
  const ContactLawSpec& spec() const { return spec_; }
  bool has_capillary() const { return capillary_->active(); }
  /// [m] largest gap at which the pair still interacts (capillary rupture), 0 without bridges.
  double interaction_range(double r_a, double r_b) const {
    return capillary_->rupture_distance(r_a, r_b);
  }
  /// [m] the same for a pair whose liquid has surface tension gamma_t [N/m].
  double interaction_range(double r_a, double r_b, double gamma_t) const {
    return capillary_->rupture_distance(r_a, r_b, gamma_t);
  }

  /// Evaluates the slots; `touching` is g.delta > 0. Returns false when the pair exerts nothing
  /// (apart and without a bridge): then the caller resets the contact history.
  bool evaluate(const ContactGeometry& g, const PairParams& p, double* history,
                ContactResult& out) const;
  /// [J] elastic energy stored in the contact (normal, tangential and rolling springs).
  double stored_energy(const ContactGeometry& g, const PairParams& p, const double* history) const;

 private:
  ContactLawSpec spec_;
  std::unique_ptr<NormalModel> normal_;
  std::unique_ptr<TangentialModel> tangential_;
  std::unique_ptr<RollingModel> rolling_;
  std::unique_ptr<CapillaryModel> capillary_;
  Layout layout_;
  int off_t_ = 0;
  int off_r_ = 0;
  int stride_ = 0;
};  // class ContactLaw

}  // namespace aspi::dem
