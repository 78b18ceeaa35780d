// Critical displacement u_c of a curve after Audibert & Nyman (1977) (docs/theory.md section 4).
#include "guidelines/audibert_nyman.hpp"

#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace aspi::guidelines {

AudibertNymanResult audibert_nyman(const std::vector<double>& u, const std::vector<double>& F) {
  if (u.size() != F.size() || u.size() < 2) {
    throw std::invalid_argument("audibert_nyman: need equally long u and F with >= 2 samples");
  }
  std::size_t i_peak = 0;
  for (std::size_t i = 0; i < F.size(); ++i) {
    if (!std::isfinite(u[i]) || !std::isfinite(F[i])) {
      throw std::invalid_argument("audibert_nyman: non-finite sample");
    }
    if (F[i] > F[i_peak]) {
      i_peak = i;
    }
  }
  const double F_peak = F[i_peak];
  if (!(F_peak > 0.0)) {
    throw std::invalid_argument("audibert_nyman: the peak force must be > 0");
  }
  const double F_70 = 0.7 * F_peak;
  // First sample at or above 70 % of the peak; interpolate from the sample before it (or from
  // the origin when the very first sample is already above).
  std::size_t j = 0;
  while (F[j] < F_70) {
    ++j;
  }
  double u_70 = u[j];
  if (F[j] > F_70) {
    const double u_prev = j == 0 ? 0.0 : u[j - 1];
    const double F_prev = j == 0 ? 0.0 : F[j - 1];
    u_70 = u_prev + (F_70 - F_prev) / (F[j] - F_prev) * (u[j] - u_prev);
  }
  if (!(u_70 > 0.0)) {
    throw std::invalid_argument("audibert_nyman: the curve reaches 70 % of its peak at u <= 0");
  }
  return AudibertNymanResult{u_70 / 0.7, F_peak, u[i_peak], u_70};
}

}  // namespace aspi::guidelines
