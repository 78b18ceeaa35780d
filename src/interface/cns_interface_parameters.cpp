// Range checks of the CNS interface parameters and the retention curve they carry.
#include "interface/cns_interface_parameters.hpp"

#include <cmath>
#include <stdexcept>

namespace aspi::interface {

double RetentionCurve::degree_of_saturation(double suction) const {
  if (a <= 0.0 || suction <= 0.0) return 1.0;
  return std::pow(1.0 + std::pow(a * suction, n), -m);
}

namespace {
void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("interface parameter out of range: ") + what);
}
}  // namespace

void CnsInterfaceParameters::validate() const {
  require(M_c > 0.0 && M_c < 3.0, "M_c must be in (0, 3)");
  require(n_b >= 0.0, "n_b must be >= 0");
  require(n_d >= 0.0, "n_d must be >= 0");
  require(c_int >= 0.0, "c_int must be >= 0");
  require(k_t > 0.0 && k_n > 0.0, "k_t and k_n must be > 0");
  require(n_e >= 0.0 && n_e <= 1.0, "n_e must be in [0, 1]");
  require(h > 0.0, "h must be > 0");
  require(A_d >= 0.0, "A_d must be >= 0");
  require(e_Gamma > 0.0 && lambda_c >= 0.0 && xi > 0.0,
          "critical state line (e_Gamma, lambda_c, xi)");
  require(t_s > 0.0, "t_s must be > 0");
  require(e_0 > 0.0, "e_0 must be > 0");
  require(psi_formed > 0.0, "psi_formed must be > 0");
  require(e_min > 0.0 && e_min < e_0, "e_min must be in (0, e_0)");
  require(c_alpha >= 0.0 && A_z >= 0.0 && c_zeta >= 0.0 && de_zeta >= 0.0,
          "cyclic memory parameters must be >= 0");
  require(kappa_int >= 0.0, "kappa_int must be >= 0");
  require(c_s >= 0.0, "c_s must be >= 0");
  require(h_b >= 0.0, "h_b must be >= 0");
  require(t_b >= 0.0 && t_b <= 1.0, "t_b must be in [0, 1]");
  require(swrc.a >= 0.0 && swrc.n > 0.0 && swrc.m > 0.0, "retention curve (a, n, m)");
}

}  // namespace aspi::interface
