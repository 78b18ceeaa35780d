// The four slot base classes of the DEM contact law (docs/design.md "DEM reference").
#pragma once

#include <memory>
#include <string>

#include "dem/contact_geometry.hpp"
#include "dem/material.hpp"

namespace aspi::dem {

/// Normal slot: returns the normal force (compression +) of a touching contact.
class NormalModel {
 public:
  virtual ~NormalModel() = default;
  virtual std::string name() const = 0;
  virtual int history_size() const { return 0; }
  /// f_n of a contact with delta > 0; adds its dissipation [J] to `dissipated`.
  virtual double force(const ContactGeometry& g, const PairParams& p, double* history,
                       double& dissipated) const = 0;
  /// [J] elastic energy stored in the normal spring.
  virtual double stored_energy(const ContactGeometry& g, const PairParams& p,
                               const double* history) const = 0;
};  // class NormalModel

/// Tangential slot: updates its history and returns the tangential force on a.
class TangentialModel {
 public:
  virtual ~TangentialModel() = default;
  virtual std::string name() const = 0;
  virtual int history_size() const { return 0; }
  virtual bool active() const { return true; }
  /// f_n [N] is the normal force that bounds the Coulomb limit (contact plus capillary).
  virtual Vec3 force(const ContactGeometry& g, const PairParams& p, double f_n, double* history,
                     double& dissipated) const = 0;
  virtual double stored_energy(const PairParams& p, const double* history) const = 0;
};  // class TangentialModel

/// Rolling slot: updates its history and returns the rolling resistance moment on a.
class RollingModel {
 public:
  virtual ~RollingModel() = default;
  virtual std::string name() const = 0;
  virtual int history_size() const { return 0; }
  virtual bool active() const { return true; }
  virtual Vec3 moment(const ContactGeometry& g, const PairParams& p, double f_n, double* history,
                      double& dissipated) const = 0;
  virtual double stored_energy(const PairParams& p, const double* history) const = 0;
};  // class RollingModel

/// Capillary slot: attraction of a pendular liquid bridge, alive also at positive gap.
class CapillaryModel {
 public:
  virtual ~CapillaryModel() = default;
  virtual std::string name() const = 0;
  virtual int history_size() const { return 0; }
  virtual bool active() const { return true; }
  /// [m] largest gap at which a bridge between radii r_a, r_b survives (0 when none).
  virtual double rupture_distance(double r_a, double r_b) const = 0;
  /// [m] the same for a pair whose liquid has surface tension gamma_t [N/m] (suction-controlled
  /// bridges depend on it; the closed forms do not).
  virtual double rupture_distance(double r_a, double r_b, double /*gamma_t*/) const {
    return rupture_distance(r_a, r_b);
  }
  /// [m^3] liquid held by the bridge of this contact (a wall holds half the mirror pair's
  /// bridge); 0 when none. Reporting only (degree of saturation).
  virtual double bridge_volume(const ContactGeometry& /*g*/, const PairParams& /*p*/) const {
    return 0.0;
  }
  /// [N] attraction >= 0; history holds the bridge state (created at contact, ruptured beyond
  /// rupture_distance). For delta > 0 the force is that at zero gap (docs/theory.md section 8).
  virtual double force(const ContactGeometry& g, const PairParams& p, double* history) const = 0;
};  // class CapillaryModel

}  // namespace aspi::dem
