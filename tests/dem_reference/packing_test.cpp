// Unit tests of sample generation: gradation sampling by number from a mass-passing curve.
#include "dem/packing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aspi::dem {
namespace {

SizeDistribution sand() {
  SizeDistribution g;
  g.diameters = {1.0e-3, 1.5e-3, 2.0e-3};
  g.passing = {0.0, 0.4, 1.0};
  return g;
}

TEST(SizeDistribution, RejectsBadGradations) {
  SizeDistribution g = sand();
  EXPECT_NO_THROW(g.validate());
  g.passing = {0.0, 0.4, 0.9};
  EXPECT_THROW(g.validate(), std::invalid_argument);
  g = sand();
  g.diameters = {1.0e-3, 0.9e-3, 2.0e-3};
  EXPECT_THROW(g.validate(), std::invalid_argument);
  g = sand();
  g.passing = {0.0, 0.6, 0.5};
  EXPECT_THROW(g.validate(), std::invalid_argument);
  g.diameters = {1e-3};
  g.passing = {1.0};
  EXPECT_THROW(g.validate(), std::invalid_argument);
}

// Sampled diameters stay in range, rise with u, and their mass passing 1.5 mm is the curve's 0.4.
TEST(SizeDistribution, SamplesReproduceTheMassPassingCurve) {
  const SizeDistribution g = sand();
  EXPECT_NEAR(g.diameter_at(0.0), 1.0e-3, 1e-12);
  EXPECT_NEAR(g.diameter_at(1.0), 2.0e-3, 1e-12);
  double last = 0.0;
  double mass = 0.0;
  double fine = 0.0;
  double d3 = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double d = g.diameter_at((k + 0.5) / n);
    EXPECT_GE(d, last);
    last = d;
    mass += d * d * d;
    d3 += d * d * d;
    if (d < 1.5e-3) fine += d * d * d;
  }
  EXPECT_NEAR(fine / mass, 0.4, 0.005);
  EXPECT_NEAR(d3 / n / g.mean_d3(), 1.0, 0.005);
}

TEST(SizeDistribution, PlaceGradedScalesByZoneFactor) {
  Material m;
  Domain dom{{0, 0, 0}, {0.05, 0.05, 0.05}, {false, false, false}};
  Simulation sim(ContactLawSpec{}, {m}, dom, Settings{});
  place_graded(sim, 50, sand(), 2.0, {0, 0, 0}, {0.05, 0.05, 0.025}, 0, 7, 3);
  ASSERT_EQ(sim.particles.size(), 50u);
  for (std::size_t a = 0; a < 50; ++a) {
    EXPECT_EQ(sim.particles.zone[a], 3);
    EXPECT_LE(sim.particles.r[a], 2.0e-3 + 1e-15);  // f_s * d_max / 2 at most
    EXPECT_LT(sim.particles.x[a].z, 0.025);
  }
}

}  // namespace
}  // namespace aspi::dem
