// Fibre section of a steel pipe: fibre sums for the section forces and tangent.
#include "pipeline/fibre_section.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/constants.hpp"

namespace aspi::pipeline {

namespace {}  // namespace

double von_mises(double sigma_a, double sigma_h) {
  return std::sqrt(std::max(0.0, sigma_a * sigma_a - sigma_a * sigma_h + sigma_h * sigma_h));
}

FibreSection::FibreSection(const PipeProperties& pipe, const SteelLaw& law, int n_fibres)
    : law_(law),
      n_(n_fibres),
      E_(pipe.E),
      A_(pipe.area()),
      I_(pipe.second_moment()),
      c_out_(0.5 * pipe.D) {
  law_.E = pipe.E;  // one modulus for the whole pipe
  law_.validate();
  if (!law_.elastic() && n_fibres < 8)
    throw std::invalid_argument("a fibre section needs at least 8 fibres");
  r_ = std::sqrt(2.0 * I_ / A_);
  a_ = n_ > 0 ? A_ / n_ : 0.0;
  y_.resize(n_);
  z_.resize(n_);
  for (int k = 0; k < n_; ++k) {
    const double th = 2.0 * core::pi * (k + 0.5) / n_;
    y_[k] = r_ * std::cos(th);
    z_[k] = r_ * std::sin(th);
  }
}

void FibreSection::response(const FibreState* c, const double e[3], double sigma_h, FibreState* t,
                            SectionResponse& out) const {
  if (law_.elastic()) {
    const double EA = E_ * A_, EI = E_ * I_;
    out.s[0] = EA * e[0];
    out.s[1] = EI * e[1];
    out.s[2] = EI * e[2];
    for (auto& row : out.D) row[0] = row[1] = row[2] = 0.0;
    out.D[0][0] = EA;
    out.D[1][1] = out.D[2][2] = EI;
    // Extreme stress at the outer surface, in the direction of the resultant curvature.
    const double bend = E_ * c_out_ * std::hypot(e[1], e[2]);
    out.sigma_vm_max =
        std::max(von_mises(E_ * e[0] + bend, sigma_h), von_mises(E_ * e[0] - bend, sigma_h));
    return;
  }
  double N = 0, Mv = 0, Mw = 0, k00 = 0, k01 = 0, k02 = 0, k11 = 0, k12 = 0, k22 = 0, vm = 0;
  for (int k = 0; k < n_; ++k) {
    const double y = y_[k], z = z_[k];
    const double eps = e[0] - y * e[1] - z * e[2];
    double et;
    const double sig = law_.stress(c[k], eps, sigma_h, t[k], et);
    N += sig;
    Mv -= sig * y;
    Mw -= sig * z;
    k00 += et;
    k01 -= et * y;
    k02 -= et * z;
    k11 += et * y * y;
    k12 += et * y * z;
    k22 += et * z * z;
    vm = std::max(vm, von_mises(sig, sigma_h));
  }
  const double a = a_;
  out.s[0] = a * N;
  out.s[1] = a * Mv;
  out.s[2] = a * Mw;
  out.D[0][0] = a * k00;
  out.D[0][1] = out.D[1][0] = a * k01;
  out.D[0][2] = out.D[2][0] = a * k02;
  out.D[1][1] = a * k11;
  out.D[1][2] = out.D[2][1] = a * k12;
  out.D[2][2] = a * k22;
  out.sigma_vm_max = vm;
}

void save_fibres(const FibreState* f, int n, std::vector<double>& out) {
  for (int k = 0; k < n; ++k)
    out.insert(out.end(),
               {f[k].eps, f[k].sigma, f[k].eps_r, f[k].sigma_r, f[k].mode, f[k].sigma_env});
}

void restore_fibres(FibreState* f, int n, const double*& in) {
  for (int k = 0; k < n; ++k) {
    f[k] = FibreState{in[0], in[1], in[2], in[3], in[4], in[5]};
    in += 6;
  }
}

}  // namespace aspi::pipeline
