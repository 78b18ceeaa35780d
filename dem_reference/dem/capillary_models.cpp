// Capillary slot: closed-form constant-volume bridges and suction-controlled Laplace-Young ones.
#include "dem/capillary_models.hpp"

#include <cmath>
#include <stdexcept>

#include "dem/capillary_closed_forms.hpp"

namespace aspi::dem {

CapillaryClosedForm::CapillaryClosedForm(Law law, double volume, double theta)
    : law_(law), volume_(volume), theta_(theta) {
  if (!(volume > 0.0) || !std::isfinite(volume))
    throw std::invalid_argument("capillary: bridge_volume must be > 0");
  if (!(theta >= 0.0 && theta < M_PI / 2))
    throw std::invalid_argument("capillary: contact_angle must be in [0, 90) deg");
  s_c_ = rupture_distance_lian(volume_, theta_);
}

std::string CapillaryClosedForm::name() const {
  return law_ == Law::willett ? "willett" : "rabinovich";
}

double CapillaryClosedForm::rupture_distance(double, double) const { return s_c_; }

double CapillaryClosedForm::force(const ContactGeometry& g, const PairParams& p,
                                  double* history) const {
  double gap = -g.delta;  // [m]
  if (g.wall) gap *= 2.0;
  if (gap <= 0.0) history[0] = 1.0;  // created at contact
  if (history[0] == 0.0) return 0.0;
  if (gap > s_c_) {
    history[0] = 0.0;  // ruptured
    return 0.0;
  }
  const double R = 2.0 * g.r_a * g.r_b / (g.r_a + g.r_b);  // [m]
  return law_ == Law::willett ? willett_force(R, gap, volume_, p.gamma_t, theta_)
                              : rabinovich_force(R, gap, volume_, p.gamma_t, theta_);
}

CapillaryLaplaceYoung::CapillaryLaplaceYoung(double suction, double theta)
    : suction_(suction), theta_(theta) {
  if (!(suction > 0.0) || !std::isfinite(suction))
    throw std::invalid_argument("capillary: suction must be > 0");
  if (!(theta >= 0.0 && theta < M_PI / 2))
    throw std::invalid_argument("capillary: contact_angle must be in [0, 90) deg");
  table_ = LaplaceYoungTable::shared(theta);
}

double CapillaryLaplaceYoung::rupture_distance(double r_a, double r_b, double gamma_t) const {
  if (!(gamma_t > 0.0)) return 0.0;
  const double R = 2.0 * r_a * r_b / (r_a + r_b);  // [m]
  return R * table_->rupture_gap(suction_ * R / gamma_t);
}

double CapillaryLaplaceYoung::force(const ContactGeometry& g, const PairParams& p,
                                    double* history) const {
  double gap = -g.delta;  // [m]
  if (g.wall) gap *= 2.0;
  if (gap <= 0.0) history[0] = 1.0;  // created at contact
  if (history[0] == 0.0 || !(p.gamma_t > 0.0)) return 0.0;
  const double R = g.wall ? g.r_a : 2.0 * g.r_a * g.r_b / (g.r_a + g.r_b);  // [m]
  double f = 0.0;
  if (!table_->lookup_force(suction_ * R / p.gamma_t, gap / R, f)) {
    history[0] = 0.0;  // ruptured: no Laplace-Young solution at this gap
    return 0.0;
  }
  return p.gamma_t * R * f;
}

double CapillaryLaplaceYoung::bridge_volume(const ContactGeometry& g, const PairParams& p) const {
  if (!(p.gamma_t > 0.0)) return 0.0;
  const double R = g.wall ? g.r_a : 2.0 * g.r_a * g.r_b / (g.r_a + g.r_b);  // [m]
  double gap = -g.delta;
  if (g.wall) gap *= 2.0;
  double f = 0.0;
  double v = 0.0;
  if (!table_->lookup(suction_ * R / p.gamma_t, gap / R, f, v)) return 0.0;
  return (g.wall ? 0.5 : 1.0) * v * R * R * R;
}

}  // namespace aspi::dem
