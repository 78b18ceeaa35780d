// Unit tests of the pipeline analysis: step cut-back, commit/revert of soil states, the interface
// pipe section as the axial law, options and input checks.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numeric>

#include "core/errors.hpp"
#include "interface/cns_interface_model.hpp"
#include "interface_section_spring.hpp"
#include "pipeline/pipeline_analysis.hpp"

namespace {

using namespace aspi::pipeline;

/// A linear spring that refuses any trial more than max_increment away from its committed
/// displacement, as an interface model does when a step is too large for its integrator.
class StepLimitedSpring final : public SoilSpring {
 public:
  StepLimitedSpring(double k, double max_increment) : k_(k), max_(max_increment) {}
  bool trial(double z, std::string& why) override {
    if (std::abs(z - z_committed_) > max_) {
      why = "increment too large";
      return false;
    }
    z_trial_ = z;
    return true;
  }
  void update() override { z_committed_ = z_trial_; }
  void revert() override { z_trial_ = z_committed_; }
  double resistance() const override { return k_ * z_trial_; }
  double tangent() const override { return k_; }
  void save_state(std::vector<double>& out) const override { out.push_back(z_committed_); }
  void restore_state(const double*& in) override { z_committed_ = z_trial_ = *in++; }

 private:
  double k_, max_;
  double z_committed_ = 0.0, z_trial_ = 0.0;
};

SpringFactory linear(double k) {
  return [k](double) { return std::make_unique<LinearSpring>(k); };
}

PipelineSetup thermal(SpringFactory axial, int steps) {
  PipelineSetup s;
  s.length = 200.0;
  s.elements = 200;
  s.axial = std::move(axial);
  s.lateral = linear(1e6);
  s.vertical = linear(1e6);
  s.stages = {LoadStage{"heat", 50.0, 0.0, 0.0, steps}};
  return s;
}

/// The setup with one case PETSc option, under a prefix of its own.
PipelineSetup with_option(PipelineSetup s, const std::string& prefix, const std::string& name,
                          const std::string& value) {
  s.options_prefix = prefix;
  s.petsc_options = {{name, value}};
  return s;
}

TEST(PipelineAnalysis, CutsTheStepWhenASpringFailsAndReachesTheSameAnswer) {
  PipelineAnalysis reference(thermal(linear(5e6), 1));
  reference.run();
  // The end moves 11.5 mm; 1 mm per increment forces several cuts from a single nominal step.
  PipelineAnalysis cut(
      thermal([](double) { return std::make_unique<StepLimitedSpring>(5e6, 1e-3); }, 1));
  cut.run();
  int cuts = 0;
  for (const StepRecord& r : cut.history()) cuts += r.cuts;
  EXPECT_GT(cuts, 0);
  EXPECT_GT(cut.history().size(), 1u);
  EXPECT_DOUBLE_EQ(cut.history().back().lambda, 1.0);
  if (cut.rank() != 0) return;
  EXPECT_NEAR(cut.profile().u.front().ux, reference.profile().u.front().ux, 1e-10);
}

// -aspi_max_translation shortens a Newton update that would move a node further: the linear
// problem that Newton solves in one update (the free end moves 11.5 mm) then takes at least
// 11.5 damped updates of 1 mm, and reaches the same answer.
TEST(PipelineAnalysis, ShortensNewtonUpdatesToTheLongestTranslation) {
  PipelineAnalysis reference(thermal(linear(5e6), 1));
  reference.run();
  PipelineAnalysis limited(
      with_option(thermal(linear(5e6), 1), "maxtranslation_", "aspi_max_translation", "1e-3"));
  limited.run();
  ASSERT_EQ(reference.history().size(), 1u);
  ASSERT_EQ(limited.history().size(), 1u);
  EXPECT_LE(reference.history().back().newton_iterations, 2);
  EXPECT_GE(limited.history().back().newton_iterations, 12);
  if (limited.rank() != 0) return;
  EXPECT_GT(std::abs(reference.profile().u.front().ux), 11e-3);
  EXPECT_NEAR(limited.profile().u.front().ux, reference.profile().u.front().ux, 1e-10);
}

// The secant predictor extrapolates the last two converged states to the next load factor: on
// a linear problem under equal increments that is the answer, so every increment after a
// stage's first converges without a Newton update; without it each one needs an update. Both
// reach the same state.
TEST(PipelineAnalysis, SecantPredictorStartsIncrementsFromTheExtrapolatedState) {
  PipelineAnalysis without(
      with_option(thermal(linear(5e6), 4), "nopredictor_", "aspi_extrapolate", "false"));
  without.run();
  PipelineAnalysis with(thermal(linear(5e6), 4));
  with.run();
  ASSERT_EQ(with.history().size(), 4u);
  ASSERT_EQ(without.history().size(), 4u);
  for (std::size_t k = 1; k < 4; ++k) {
    EXPECT_EQ(with.history()[k].newton_iterations, 0) << "increment " << k + 1;
    EXPECT_GE(without.history()[k].newton_iterations, 1) << "increment " << k + 1;
  }
  if (with.rank() != 0) return;
  EXPECT_NEAR(with.profile().u.front().ux, without.profile().u.front().ux, 1e-10);
}

TEST(PipelineAnalysis, RefusesANonPositiveLongestTranslation) {
  PipelineAnalysis a(
      with_option(thermal(linear(5e6), 1), "badtranslation_", "aspi_max_translation", "0"));
  EXPECT_THROW(a.run(), std::invalid_argument);
}

TEST(PipelineAnalysis, FailsWithAComputationErrorBelowTheSmallestStep) {
  PipelineAnalysis a(
      thermal([](double) { return std::make_unique<StepLimitedSpring>(5e6, 1e-9); }, 1));
  EXPECT_THROW(a.run(), aspi::core::ComputationError);
}

// The diagnosis of a failed increment says where (stage, step, load factor), which criterion
// stopped the cuts and why the last try failed.
TEST(PipelineAnalysis, DiagnosesAFailedIncrement) {
  auto message = [](const PipelineSetup& s) {
    try {
      PipelineAnalysis a(s);
      a.run();
    } catch (const aspi::core::ComputationError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto limited = [](double max_increment) {
    return thermal(
        [max_increment](double) { return std::make_unique<StepLimitedSpring>(5e6, max_increment); },
        1);
  };
  const std::string smallest = message(limited(1e-9));
  EXPECT_NE(smallest.find("stage 'heat' step 1"), std::string::npos) << smallest;
  EXPECT_NE(smallest.find("from load factor 0"), std::string::npos) << smallest;
  EXPECT_NE(smallest.find("below -aspi_dlambda_min"), std::string::npos) << smallest;
  EXPECT_NE(smallest.find("Newton: DIVERGED_"), std::string::npos) << smallest;
  // The end moves 11.5 mm and the spring takes 1 mm per trial: one cut is not enough.
  const std::string most = message(with_option(limited(1e-3), "onecut_", "aspi_max_cuts", "1"));
  EXPECT_NE(most.find("after 2 cuts the most step cuts, -aspi_max_cuts = 1"), std::string::npos)
      << most;
}

TEST(PipelineAnalysis, InterfaceSectionAsAxialLawCommitsOnlyConvergedStates) {
  PipelineSetup s;
  s.length = 30.0;
  s.elements = 30;
  const aspi::pipeline::testing::InterfaceSections sections;
  s.axial = sections.springs();
  s.lateral = linear(1e6);
  s.vertical = linear(1e6);
  s.stages = {LoadStage{"heat", 30.0, 0.0, 0.0, 6}};
  PipelineAnalysis a(s);
  a.run();
  ASSERT_EQ(a.history().size(), 6u);
  if (a.rank() != 0) return;
  const Profile& p = a.profile();
  // A free pipe under temperature alone is self-equilibrated: the soil forces sum to zero.
  double sum = 0.0, peak = 0.0;
  for (size_t i = 0; i < p.x.size(); ++i) {
    const double l = (i == 0 || i + 1 == p.x.size()) ? 0.5 : 1.0;
    sum += l * a.element_length() * p.r_x[i];
    peak = std::max(peak, std::abs(p.r_x[i]));
  }
  EXPECT_NEAR(sum, 0.0, 1e-6 * peak * s.length);
  EXPECT_GT(peak, 0.0);
  // The end node's soil state is the one a fresh section reaches when driven through the end's
  // converged slips only: trial states of Newton iterates and cut steps never leaked in.
  aspi::interface::PipeSection replay(*sections.model, sections.section);
  std::string why;
  for (const StepRecord& r : a.history()) {
    ASSERT_TRUE(replay.trial(r.ux_start, why)) << why;
    replay.update();
  }
  EXPECT_NEAR(p.r_x.front(), replay.resistance(), 1e-9 * std::abs(replay.resistance()));
  EXPECT_LT(p.r_x.front(), 0.0);  // the end moves -x, the soil pushes back
}

TEST(PipelineAnalysis, ReadsItsKnobsFromPetscOptionsUnderThePrefix) {
  PipelineSetup s = thermal(linear(5e6), 2);
  s.options_prefix = "knobtest_";
  PetscOptionsSetValue(nullptr, "-knobtest_aspi_growth", "0.5");
  PipelineAnalysis a(s);
  EXPECT_THROW(a.run(), std::invalid_argument);
  PetscOptionsClearValue(nullptr, "-knobtest_aspi_growth");
}

TEST(PipelineAnalysis, CaseOptionsApplyToItsSolverOnlyAndYieldToTheCommandLine) {
  PipelineSetup s = thermal(linear(5e6), 2);
  s.options_prefix = "caseopt_";
  s.petsc_options = {{"aspi_growth", "0.5"}};  // invalid: the solver must see it
  PipelineAnalysis bad(s);
  EXPECT_THROW(bad.run(), std::invalid_argument);
  PetscBool left = PETSC_TRUE;
  PetscOptionsHasName(nullptr, nullptr, "-caseopt_aspi_growth", &left);
  EXPECT_FALSE(left);                                            // cleared after the solver read it
  PetscOptionsSetValue(nullptr, "-caseopt_aspi_growth", "1.2");  // the command line wins
  PipelineAnalysis good(s);
  EXPECT_NO_THROW(good.run());
  PetscOptionsClearValue(nullptr, "-caseopt_aspi_growth");
}

TEST(PipelineAnalysis, RejectsBadSetup) {
  PipelineSetup s = thermal(linear(5e6), 2);
  s.stages.clear();
  EXPECT_THROW(PipelineAnalysis{s}, std::invalid_argument);
  s = thermal(linear(5e6), 0);
  EXPECT_THROW(PipelineAnalysis{s}, std::invalid_argument);
  s = thermal(linear(5e6), 2);
  s.ground = {GroundMovement::Kind::block, 0, 10.0, 5.0, 0.1};
  EXPECT_THROW(PipelineAnalysis{s}, std::invalid_argument);
}

TEST(PipelineAnalysis, RejectsPrescribedMovementOnAFreeDof) {
  PipelineSetup s = thermal(linear(5e6), 2);
  s.prescribed_end[1] = 0.1;  // uy of the end is free
  EXPECT_THROW(PipelineAnalysis{s}, std::invalid_argument);
  s.fixed_end[1] = true;
  EXPECT_NO_THROW(PipelineAnalysis{s});
  s.prescribed_end[1] = std::nan("");
  EXPECT_THROW(PipelineAnalysis{s}, std::invalid_argument);
}

// Both ends held laterally, the far one moved d sideways, no lateral soil and the rotations rz
// free: the pipe turns as a rigid straight line (no lateral load, linear geometry), so every
// element's chord turns by atan(d/L) exactly; the reactions are 0.
TEST(PipelineAnalysis, ChordRotationOfARigidTurnIsAtanOfTheEndMovementOverTheLength) {
  const double L = 20.0, d = 10.0;  // atan(0.5) = 0.4636 rad, beyond the element's 0.3 rad
  PipelineSetup s;
  s.length = L;
  s.elements = 8;
  s.axial = linear(1e6);
  s.vertical = linear(1e6);  // no lateral springs
  s.fixed_start = {false, true, false, true, false, false};
  s.fixed_end = {false, true, false, false, false, false};
  s.prescribed_end = {0, d, 0, 0, 0, 0};
  s.stages = {LoadStage{"turn", 0.0, 0.0, 1.0, 2}};
  PipelineAnalysis a(s);
  a.run();
  if (a.rank() != 0) return;
  const Profile& p = a.profile();
  ASSERT_EQ(p.chord_rotation.size(), 8u);
  for (double r : p.chord_rotation) EXPECT_NEAR(r, std::atan(d / L), 1e-9);
  EXPECT_GT(p.chord_rotation[0], kChordRotationLimit);
  EXPECT_NEAR(p.u[4].uy, 0.5 * d, 1e-9);
  EXPECT_NEAR(p.reaction_end[1], 0.0, 1e-3);
  EXPECT_NEAR(p.reaction_start[1], 0.0, 1e-3);
}

// The interface state along the pipe is the axial springs' own: a section spring over the first
// 10 m and a linear spring beyond (NaN there), after a heat-up that makes the ends slip.
TEST(PipelineAnalysis, ProfileCarriesTheInterfaceStateWhereTheAxialLawIsTheSection) {
  PipelineSetup s;
  s.length = 30.0;
  s.elements = 30;
  const aspi::pipeline::testing::InterfaceSections sections;
  s.axial = [near = sections.springs()](double x) -> std::unique_ptr<SoilSpring> {
    if (x < 10.0) return near(x);
    return std::make_unique<LinearSpring>(5e6);
  };
  s.lateral = linear(1e6);
  s.vertical = linear(1e6);
  s.stages = {LoadStage{"heat", 30.0, 0.0, 0.0, 4}};
  int size = 1;
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  if (size > 1) GTEST_SKIP() << "checks every node's spring, which one rank holds";
  PipelineAnalysis a(s);
  a.run();
  const Profile& p = a.profile();
  ASSERT_EQ(p.interface_shear_stress.size(), p.x.size());
  const int i_void = sections.model->info().index_of("void_ratio");
  const int i_slip = sections.model->info().index_of("plastic_slip");
  ASSERT_GE(i_void, 0);
  ASSERT_GE(i_slip, 0);
  for (std::size_t i = 0; i < p.x.size(); ++i) {
    const auto* spring =
        dynamic_cast<const PipeSectionSpring*>(a.axial_spring(static_cast<int>(i)));
    if (!spring) {
      EXPECT_TRUE(std::isnan(p.interface_shear_stress[i])) << i;
      EXPECT_TRUE(std::isnan(p.interface_void_ratio[i])) << i;
      continue;
    }
    const aspi::interface::PipeSection& sec = spring->section();
    EXPECT_DOUBLE_EQ(p.interface_shear_stress[i], sec.mean_shear_stress()) << i;
    EXPECT_DOUBLE_EQ(p.interface_contact_pressure[i], sec.mean_contact_pressure()) << i;
    EXPECT_DOUBLE_EQ(p.interface_settlement[i], sec.settlement()) << i;
    double e = 0.0, slip = 0.0;
    for (int k = 0; k < aspi::interface::PipeSection::kPoints; ++k) {
      e += sec.point(k).committed().internal[i_void] / aspi::interface::PipeSection::kPoints;
      slip += sec.point(k).committed().internal[i_slip] / aspi::interface::PipeSection::kPoints;
    }
    EXPECT_NEAR(p.interface_void_ratio[i], e, 1e-14) << i;
    EXPECT_NEAR(p.interface_plastic_slip[i], slip, 1e-14) << i;
    // The section's shear resists the slip: its resistance pi D <tau> is the soil force.
    EXPECT_NEAR(M_PI * sections.section.D * p.interface_shear_stress[i], p.r_x[i],
                1e-9 * std::abs(p.r_x[i]) + 1e-9)
        << i;
  }
  EXPECT_GT(p.interface_contact_pressure[0], 0.0);  // compression +
  EXPECT_LT(p.interface_shear_stress[0], 0.0);      // the hot end moves -x
  EXPECT_TRUE(std::isnan(p.interface_shear_stress[20]));
}

TEST(GroundMovement, BlockAndStepPatterns) {
  const GroundMovement block{GroundMovement::Kind::block, 0, 10.0, 20.0, 0.4};
  EXPECT_DOUBLE_EQ(block.at(5.0)[0], 0.0);
  EXPECT_DOUBLE_EQ(block.at(10.0)[0], 0.2);
  EXPECT_DOUBLE_EQ(block.at(15.0)[0], 0.4);
  EXPECT_DOUBLE_EQ(block.at(25.0)[0], 0.0);
  const GroundMovement step{GroundMovement::Kind::step, 1, 10.0, 0.0, 0.4};
  EXPECT_DOUBLE_EQ(step.at(5.0)[1], -0.2);
  EXPECT_DOUBLE_EQ(step.at(10.0)[1], 0.0);
  EXPECT_DOUBLE_EQ(step.at(15.0)[1], 0.2);
}

}  // namespace
