// Verification of guidelines/audibert_nyman.hpp on a curve of known u_c (docs/theory.md section 4).
#include "guidelines/audibert_nyman.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace aspi::guidelines {
namespace {

TEST(AudibertNymanVerify, SineRiseWithSoftening) {
  // F = F_p*sin(pi/2*u/u_p) up to u_p = 5 mm, softening after. 0.7 = sin(pi/2*x) gives
  // x = (2/pi)*asin(0.7) = 0.4936334, u_70 = 2.468167 mm, u_c = u_70/0.7 = 3.525953 mm; the
  // chord between samples 5 um apart shifts u_70 by about 1e-9 m.
  const double pi = std::acos(-1.0);
  std::vector<double> u;
  std::vector<double> F;
  for (int i = 0; i <= 2000; ++i) {
    const double ui = i * 5e-6;  // 0 .. 10 mm
    u.push_back(ui);
    F.push_back(ui <= 5e-3 ? 9.49e3 * std::sin(0.5 * pi * ui / 5e-3)
                           : 9.49e3 * (1.0 - 0.3 * (ui - 5e-3) / 5e-3));
  }
  const AudibertNymanResult r = audibert_nyman(u, F);
  EXPECT_NEAR(r.F_peak, 9.49e3, 1e-9);
  EXPECT_NEAR(r.u_peak, 5e-3, 1e-12);
  EXPECT_NEAR(r.u_c, 3.5259527e-3, 3e-9);
}

}  // namespace
}  // namespace aspi::guidelines
