// Fibre section of a thin-walled steel pipe: N, M and the 3x3 section tangent from fibres around
// the wall, with the hoop stress of internal pressure (docs/theory.md section 6).
#pragma once

#include <vector>

#include "pipeline/beam_element.hpp"
#include "pipeline/steel_law.hpp"

namespace aspi::pipeline {

/// Generalised section quantities in the element's local frame (axis 1 along the pipe, 2 lateral,
/// 3 vertical): strains e = [eps, kappa_v, kappa_w] with eps the centreline axial strain minus the
/// free strain alpha dT - nu sigma_h / E (m/m, tension +), kappa_v = v'' and kappa_w = w'' the
/// curvatures of the lateral (v) and vertical (w) deflections (1/m). A fibre at (y, z) has the
/// effective strain eps - y kappa_v - z kappa_w. Conjugate forces s = [N, M_v, M_w]: N = int sigma
/// dA (N, tension +), M_v = -int sigma y dA and M_w = -int sigma z dA (N m), so that the work is
/// s . e and an elastic section has s = [EA eps, EI kappa_v, EI kappa_w].
struct SectionResponse {
  double s[3];     ///< [N (N), M_v (N m), M_w (N m)]
  double D[3][3];  ///< ds/de (N, N m, N m^2)
  /// Largest von Mises stress with the hoop stress (Pa): over the fibres, or for an elastic law
  /// at the outer surface (D/2) in the plane of the resultant curvature.
  double sigma_vm_max;
};

/// The pipe's wall as `n` fibres of equal area A/n at angles 2 pi (k + 1/2)/n (from the lateral
/// axis towards up), all at the radius r_f = sqrt(2 I / A) (about the mean radius) so that the
/// fibre sums give the exact A and I of the tube. State: one FibreState per fibre; the caller
/// stores n of them per integration point (committed and trial). An elastic law uses the closed
/// form and no fibre states. The law's E is replaced by the pipe's.
class FibreSection {
 public:
  FibreSection() = default;
  FibreSection(const PipeProperties& pipe, const SteelLaw& law, int n_fibres);
  int fibres() const { return law_.elastic() ? 0 : n_; }  ///< states per integration point
  const SteelLaw& law() const { return law_; }
  double fibre_radius() const { return r_; }  ///< r_f (m)

  /// Response at generalised strain e and hoop stress sigma_h (Pa) from the committed fibre
  /// states c (n of them, ignored when elastic); writes the trial states t.
  void response(const FibreState* c, const double e[3], double sigma_h, FibreState* t,
                SectionResponse& out) const;

 private:
  SteelLaw law_;
  int n_ = 0;
  double E_ = 0.0, A_ = 0.0, I_ = 0.0, c_out_ = 0.0, r_ = 0.0, a_ = 0.0;  // a_: fibre area (m^2)
  std::vector<double> y_, z_;                                             // fibre coordinates (m)
};

/// Plane-stress von Mises stress of axial sigma_a and hoop sigma_h (Pa).
double von_mises(double sigma_a, double sigma_h);

/// Appends n fibre states to `out` (checkpoints); restore_fibres reads the same values back.
void save_fibres(const FibreState* f, int n, std::vector<double>& out);
void restore_fibres(FibreState* f, int n, const double*& in);

}  // namespace aspi::pipeline
