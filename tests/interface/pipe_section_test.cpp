// Unit tests of the pipe-section hybrid element: pressures, equilibrium, tangent, substeps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "interface/cns_interface_model.hpp"
#include "interface/pipe_section.hpp"

namespace {

using namespace aspi::interface;

PipeSectionSetup box_section() {
  PipeSectionSetup s;
  s.D = 0.102;
  s.weight = 95.8;
  s.sigma_c = 34e3;
  s.K0 = 0.363;
  s.k_cns = 3e7;
  s.unloading_ratio = 2.5;
  s.vertical = {230e3, 0.0102, 20e3, 0.01};
  return s;
}

/// Vertical resultant (upward, N/m) of the contact pressures on the pipe.
double upward_contact_force(const PipeSection& section, double D) {
  const double w[5] = {1.0 / 8, 2.0 / 8, 2.0 / 8, 2.0 / 8, 1.0 / 8};
  double F = 0.0;
  for (int i = 0; i < PipeSection::kPoints; ++i)
    F += -std::cos(i * M_PI / 4) * w[i] * M_PI * D * section.contact_pressure(i);
  return F;
}

TEST(PipeSection, InitialPressuresFollowTheBoxAndCarryTheWeight) {
  const CnsInterfaceModel model(CnsInterfaceParameters{});
  const PipeSectionSetup setup = box_section();
  const PipeSection section(model, setup);
  EXPECT_NEAR(section.mean_contact_pressure(), 0.5 * (1 + setup.K0) * setup.sigma_c, 1e-6);
  EXPECT_NEAR(section.contact_pressure(2), setup.K0 * setup.sigma_c, 1e-6);  // springline
  EXPECT_LT(section.contact_pressure(0), setup.sigma_c);                     // crown unloads
  EXPECT_GT(section.contact_pressure(4), setup.sigma_c);                     // invert carries
  EXPECT_NEAR(upward_contact_force(section, setup.D), setup.weight, 1e-9);
  EXPECT_GT(section.settlement(), 0.0);
}

TEST(PipeSection, StaysInVerticalEquilibriumWhileSheared) {
  const CnsInterfaceModel model(CnsInterfaceParameters{});
  const PipeSectionSetup setup = box_section();
  PipeSection section(model, setup);
  std::string why;
  for (int k = 1; k <= 300; ++k) {
    ASSERT_TRUE(section.trial(k * 10e-6, why)) << why;
    section.update();
  }
  EXPECT_NEAR(upward_contact_force(section, setup.D), setup.weight, 1e-6 * setup.weight);
  EXPECT_GT(section.resistance(), 0.0);
  EXPECT_NEAR(section.resistance(), M_PI * setup.D * section.mean_shear_stress(), 1e-9);
}

TEST(VerticalSpring, InvertsTheHyperbolicLaw) {
  const VerticalSpring spring{100e3, 0.01, 20e3, 0.005};
  const double F = 50e3;
  const double w = spring.displacement_for(F);
  EXPECT_NEAR(w / (0.15 * 0.01 / 100e3 + 0.85 / 100e3 * w), F, 1e-6);
  EXPECT_LT(spring.displacement_for(-5e3), 0.0);
  EXPECT_THROW(spring.displacement_for(150e3), std::runtime_error);
}

}  // namespace

namespace {

TEST(PipeSection, ResistanceTangentMatchesFiniteDifferences) {
  using namespace aspi::interface;
  CnsInterfaceParameters p;
  p.n_e = 1.0;
  p.h = 900.0;
  p.A_d = 1.0;
  p.t_s = 6.75e-3;
  const CnsInterfaceModel model(p);
  const PipeSectionSetup setup = box_section();
  std::string why;
  // Hardening with dilation, then past the peak, then just after a reversal.
  for (const double u_end : {1.0e-3, 6.0e-3}) {
    PipeSection section(model, setup);
    const int n = static_cast<int>(u_end / 10e-6);
    for (int k = 1; k <= n; ++k) {
      ASSERT_TRUE(section.trial(k * 10e-6, why)) << why;
      section.update();
    }
    for (const double du : {10e-6, -10e-6}) {
      const double u = u_end + du;
      ASSERT_TRUE(section.trial(u, why)) << why;
      const double analytic = section.resistance_tangent();
      const double h = 1e-9;
      ASSERT_TRUE(section.trial(u + h, why)) << why;
      const double Tp = section.resistance();
      ASSERT_TRUE(section.trial(u - h, why)) << why;
      const double Tm = section.resistance();
      const double fd = (Tp - Tm) / (2.0 * h);
      EXPECT_NEAR(analytic, fd, 1e-4 * std::max(std::abs(fd), 1e5)) << "u " << u << " du " << du;
      section.revert();
    }
  }
}

}  // namespace

namespace {

using namespace aspi::interface;

/// A section of the default model sheared to u_end (m) in committed steps of du (m).
PipeSection sheared(const CnsInterfaceModel& model, const PipeSectionSetup& setup, double u_end,
                    double du) {
  PipeSection section(model, setup);
  std::string why;
  const int n = static_cast<int>(std::lround(u_end / du));
  for (int k = 1; k <= n; ++k) {
    EXPECT_TRUE(section.trial(k * du, why)) << why;
    section.update();
  }
  return section;
}

/// A dense sand on a rough pipe in a hot pipeline's cover, as models/interfaces/
/// fujian_sand_rough.yaml builds it for a 323.9 mm pipe under 1.2 m of cover: a fast band memory
/// (c_zeta) makes the first millimetres after every reversal the hardest to integrate.
CnsInterfaceParameters rough_sand() {
  CnsInterfaceParameters p;
  p.M_c = 0.6619;
  p.n_b = 1.918;
  p.n_d = 2.0;
  p.k_t = 2e8;
  p.k_n = 4e8;
  p.n_e = 1.0;
  p.h = 888.9;
  p.A_d = 1.0;
  p.e_Gamma = 0.78;
  p.lambda_c = 0.02;
  p.xi = 0.7;
  p.t_s = 6.75e-3;
  p.e_0 = 0.56665;
  p.e_min = 0.526;
  p.c_alpha = 500.0;
  p.A_z = 0.3;
  p.c_zeta = 20000.0;
  p.psi_formed = 0.05;
  p.de_zeta = 0.18;
  return p;
}

PipeSectionSetup hot_pipe_section() {
  PipeSectionSetup s;
  s.D = 0.3239;
  s.weight = 722.6;
  s.sigma_c = 23120.0;
  s.K0 = 0.3626;
  s.k_cns = 6.374e6;
  s.unloading_ratio = 2.5;
  s.vertical = {546087.0, 0.03239, 28298.9, 0.0136};
  return s;
}

/// Thermal cycles at a sliding end: 0 -> 23 mm -> 0, five times, committed every 11.5 mm after
/// four Newton-like trials (short, long, then closing in). Returns T (N/m) at every commit.
std::vector<double> cycled(const CnsInterfaceModel& model, const PipeSectionSetup& setup,
                           long* substeps = nullptr) {
  PipeSection section(model, setup);
  std::vector<double> T;
  std::string why;
  double u = 0.0;
  for (int half = 0; half < 10; ++half) {
    const double du = (half % 2 == 0 ? 0.023 : -0.023) / 2;
    for (int k = 0; k < 2; ++k) {
      for (const double f : {0.7, 1.15, 0.98, 1.0})
        EXPECT_TRUE(section.trial(u + f * du, why)) << why;
      section.update();
      u += du;
      T.push_back(section.resistance());
    }
  }
  if (substeps) *substeps = section.integrated_substeps();
  return T;
}

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

// The adaptive grid (the pipeline's setting) against uniform 0.01 mm substeps through cycles:
// more accurate than the uniform 0.1 mm grid it replaced, with a quarter of its substeps.
TEST(PipeSection, AdaptiveSubstepsThroughCyclesMatchFineUniformOnes) {
  const CnsInterfaceModel model(rough_sand());
  PipeSectionSetup fine = hot_pipe_section();
  fine.min_substep = fine.max_substep = 1e-5;
  PipeSectionSetup uniform = fine;
  uniform.min_substep = uniform.max_substep = 1e-4;
  PipeSectionSetup adaptive = fine;
  adaptive.max_substep = 2e-3;
  adaptive.substep_tolerance = 2e-3;
  const std::vector<double> reference = cycled(model, fine);
  long n_uniform = 0, n_adaptive = 0;
  const std::vector<double> T_uniform = cycled(model, uniform, &n_uniform);
  const std::vector<double> T_adaptive = cycled(model, adaptive, &n_adaptive);
  double T_max = 0.0;
  for (const double T : reference) T_max = std::max(T_max, std::abs(T));
  const double e_uniform = largest_difference(T_uniform, reference) / T_max;
  const double e_adaptive = largest_difference(T_adaptive, reference) / T_max;
  // Measured: 1.72 % with 641 substeps, against 1.85 % with 2720 for uniform 0.1 mm.
  EXPECT_LT(e_adaptive, 0.02);
  EXPECT_LT(e_adaptive, e_uniform);
  EXPECT_LT(n_adaptive, n_uniform / 3) << "uniform 0.1 mm: " << n_uniform;
}

// The adaptive grid depends on the path alone: Newton iterates that reuse its states, and a
// section restored from a checkpoint (the step length carried over with it), give the fresh
// answer bit for bit.
TEST(PipeSection, AdaptiveGridGivesTheFreshAnswerAndTravelsWithCheckpoints) {
  const CnsInterfaceModel model(rough_sand());
  PipeSectionSetup setup = hot_pipe_section();
  setup.min_substep = 1e-5;
  setup.max_substep = 2e-3;
  setup.substep_tolerance = 2e-3;
  auto loaded = [&] {
    PipeSection s(model, setup);
    std::string why;
    for (const double u : {4e-3, 9e-3}) {
      EXPECT_TRUE(s.trial(u, why)) << why;
      s.update();
    }
    return s;
  };
  PipeSection iterated = loaded();
  std::string why;
  for (const double u : {15.2e-3, 11.1e-3, 13.65e-3, 8.9e-3, 16e-3, 9e-3 + 1e-7}) {
    ASSERT_TRUE(iterated.trial(u, why)) << why;
    PipeSection fresh = loaded();
    ASSERT_TRUE(fresh.trial(u, why)) << why;
    EXPECT_EQ(iterated.resistance(), fresh.resistance()) << "u " << u;
    EXPECT_EQ(iterated.resistance_tangent(), fresh.resistance_tangent()) << "u " << u;
  }
  std::vector<double> saved;
  const PipeSection original = loaded();
  original.save(saved);
  PipeSection restored(model, setup);
  const double* in = saved.data();
  restored.restore(in);
  EXPECT_EQ(in, saved.data() + saved.size());
  PipeSection continued = loaded();
  for (const double u : {14e-3, 6e-3}) {
    ASSERT_TRUE(restored.trial(u, why)) << why;
    ASSERT_TRUE(continued.trial(u, why)) << why;
    EXPECT_EQ(restored.resistance(), continued.resistance()) << "u " << u;
    restored.update();
    continued.update();
  }
}

// A long trial is integrated in substeps on a grid of max_substep from the committed slip: the
// same path as committing every 0.1 mm, including a reversal, to the section's tolerance.
TEST(PipeSection, LongTrialEqualsCommittedSubsteps) {
  const CnsInterfaceModel model(CnsInterfaceParameters{});
  PipeSectionSetup setup = box_section();
  setup.min_substep = setup.max_substep = 1e-4;
  PipeSection stepped = sheared(model, setup, 3e-3, 1e-4);
  PipeSection at_once = sheared(model, setup, 3e-3, 3e-3);
  EXPECT_NEAR(at_once.resistance(), stepped.resistance(), 1e-8 * std::abs(stepped.resistance()));
  std::string why;
  for (int k = 1; k <= 25; ++k) {  // back by 2.5 mm
    ASSERT_TRUE(stepped.trial(3e-3 - k * 1e-4, why)) << why;
    stepped.update();
  }
  ASSERT_TRUE(at_once.trial(0.5e-3, why)) << why;
  EXPECT_NEAR(at_once.resistance(), stepped.resistance(), 1e-8 * std::abs(stepped.resistance()));
  EXPECT_NEAR(at_once.settlement(), stepped.settlement(), 1e-8 * std::abs(stepped.settlement()));
}

// Newton iterates of a structural solver reuse the grid states of earlier trials since the last
// commit; the answer (force and tangent) is exactly that of a section that integrates afresh.
TEST(PipeSection, ReusedGridStatesGiveTheFreshAnswer) {
  const CnsInterfaceModel model(CnsInterfaceParameters{});
  const PipeSectionSetup setup = box_section();
  PipeSection iterated = sheared(model, setup, 1e-3, 1e-3);
  std::string why;
  for (const double u : {4.2e-3, 2.5e-3, 3.65e-3, -1e-3, 3.7e-3}) {
    ASSERT_TRUE(iterated.trial(u, why)) << why;
    PipeSection fresh = sheared(model, setup, 1e-3, 1e-3);
    ASSERT_TRUE(fresh.trial(u, why)) << why;
    EXPECT_EQ(iterated.resistance(), fresh.resistance()) << "u " << u;
    EXPECT_EQ(iterated.resistance_tangent(), fresh.resistance_tangent()) << "u " << u;
    EXPECT_EQ(iterated.settlement(), fresh.settlement()) << "u " << u;
  }
  iterated.revert();  // a step cut keeps the grid states: the committed state is unchanged
  ASSERT_TRUE(iterated.trial(3.3e-3, why)) << why;
  PipeSection fresh = sheared(model, setup, 1e-3, 1e-3);
  ASSERT_TRUE(fresh.trial(3.3e-3, why)) << why;
  EXPECT_EQ(iterated.resistance(), fresh.resistance());
}

// A trial thousands of grid substeps long keeps a bounded number of grid states (the strided
// ones thinned as they pass kKeptStates, and the furthest), and the iterates that follow it, in
// either direction and after the strided states were thinned, still give the fresh answer.
TEST(PipeSection, KeepsBoundedGridStatesAndStillGivesTheFreshAnswer) {
  const CnsInterfaceModel model(rough_sand());
  PipeSectionSetup setup = hot_pipe_section();
  setup.min_substep = setup.max_substep = 1e-5;  // uniform: 2000 grid substeps to 20 mm
  auto loaded = [&] {
    PipeSection s(model, setup);
    std::string why;
    EXPECT_TRUE(s.trial(1e-3, why)) << why;
    s.update();
    return s;
  };
  PipeSection iterated = loaded();
  std::string why;
  for (const double u : {21e-3, 7.77e-3, 20.5e-3, 13.3e-3, 30e-3, 2e-3, 29.9e-3, -3e-3, 1.2e-3}) {
    ASSERT_TRUE(iterated.trial(u, why)) << why;
    EXPECT_LE(iterated.kept_grid_states(), PipeSection::kKeptStates + 1) << "u " << u;
    PipeSection fresh = loaded();
    ASSERT_TRUE(fresh.trial(u, why)) << why;
    EXPECT_EQ(iterated.resistance(), fresh.resistance()) << "u " << u;
    EXPECT_EQ(iterated.resistance_tangent(), fresh.resistance_tangent()) << "u " << u;
    EXPECT_EQ(iterated.settlement(), fresh.settlement()) << "u " << u;
  }
  // The furthest trial (29 mm from the commit) needed 2900 grid states; far fewer were kept.
  EXPECT_GE(iterated.kept_grid_states(), PipeSection::kKeptStates / 2);
}

// Increments below linear_slip (a pipeline's anchored stretches) take the committed tangent;
// the points stay where they were, so the next real increment integrates all the way from there.
TEST(PipeSection, TinyIncrementsTakeTheCommittedTangent) {
  const CnsInterfaceModel model(CnsInterfaceParameters{});
  PipeSectionSetup setup = box_section();
  setup.linear_slip = 1e-9;
  PipeSection section = sheared(model, setup, 1e-3, 1e-4);
  const double T_c = section.resistance();
  const double k_c = section.resistance_tangent();
  std::string why;
  for (int k = 1; k <= 5; ++k) {
    const double u = 1e-3 + k * 0.1e-9;
    ASSERT_TRUE(section.trial(u, why)) << why;
    EXPECT_NEAR(section.resistance(), T_c + k_c * (u - 1e-3), 1e-9 * std::abs(T_c));
    EXPECT_EQ(section.resistance_tangent(), k_c);
    section.update();
  }
  // Integrated, an increment of 0.5 nm gives the same force to far below engineering interest.
  PipeSectionSetup exact = setup;
  exact.linear_slip = 0.0;
  PipeSection integrated = sheared(model, exact, 1e-3, 1e-4);
  ASSERT_TRUE(integrated.trial(1e-3 + 0.5e-9, why)) << why;
  EXPECT_NEAR(section.resistance(), integrated.resistance(), 1e-7 * std::abs(T_c));
  // A real increment starts from the last integrated state, as if the tiny ones never happened.
  ASSERT_TRUE(section.trial(1.5e-3, why)) << why;
  PipeSection reference = sheared(model, exact, 1e-3, 1e-4);
  ASSERT_TRUE(reference.trial(1.5e-3, why)) << why;
  EXPECT_EQ(section.resistance(), reference.resistance());
  // The linearisation point travels with a checkpoint.
  std::vector<double> saved;
  reference.update();
  reference.save(saved);
  section.update();
  PipeSection restored(model, setup);
  const double* in = saved.data();
  restored.restore(in);
  EXPECT_EQ(in, saved.data() + saved.size());
  ASSERT_TRUE(section.trial(1.5e-3 + 0.3e-9, why)) << why;
  ASSERT_TRUE(restored.trial(1.5e-3 + 0.3e-9, why)) << why;
  EXPECT_DOUBLE_EQ(restored.resistance(), section.resistance());
}

}  // namespace
