// The clayey sand's measured interface shear strengths under suction (the thesis, Chapter 6).
#include "drivers/clayey_sand_shear_table.hpp"

namespace aspi::drivers {

const std::vector<ClayeySandShearCell>& clayey_sand_shear_table() {
  struct Row {
    double suction_kPa, S_r, tau_kPa[4];
  };
  constexpr double kSigmaKPa[4] = {17.0, 34.0, 50.0, 100.0};
  constexpr Row kRows[4] = {
      {0.0, 1.000, {17.12, 26.24, 37.08, 55.98}},
      {17.3, 0.833, {25.95, 32.62, 46.60, 70.46}},
      {50.0, 0.745, {27.35, 37.52, 50.33, 75.97}},
      {70.2, 0.692, {28.07, 40.14, 53.72, 79.73}},
  };
  static const std::vector<ClayeySandShearCell> table = [&] {
    std::vector<ClayeySandShearCell> cells;
    for (const Row& r : kRows)
      for (int j = 0; j < 4; ++j)
        cells.push_back({r.suction_kPa * 1e3, r.S_r, kSigmaKPa[j] * 1e3, r.tau_kPa[j] * 1e3});
    return cells;
  }();
  return table;
}

}  // namespace aspi::drivers
