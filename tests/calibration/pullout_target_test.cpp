// Unit tests of calibration/pullout_target: a measured pull-out run with a candidate interface.
#include "calibration/pullout_target.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cases/calibration_spec_reader.hpp"
#include "cases/case_file.hpp"
#include "cases/case_setup.hpp"

namespace {

using namespace aspi;

calibration::PulloutTarget target(const std::string& case_name, const std::string& quantity) {
  calibration::PulloutTarget t;
  t.case_file = std::string(ASPI_SOURCE_DIR) + "/cases/thesis/" + case_name;
  const cases::CaseDefinition c = cases::read_case_file(t.case_file);
  t.interface = c.interface;
  t.box = cases::pullout_box(c);
  t.quantity = quantity;
  t.value = *cases::measured_value(c, quantity);
  return t;
}

// With the case's own interface the target's run is the case's run: Rough-34 peaks at
// 9.78 kN/m (README Quick start); a weaker interface (delta_cs 5 deg lower) gives less.
TEST(PulloutTarget, RunsTheCaseWithTheCandidateInterface) {
  const calibration::PulloutTarget t = target("pullout_rough_34.yaml", "peak_resistance");
  EXPECT_DOUBLE_EQ(t.value, 9.49e3);
  const double own = calibration::model_pullout_value(t, t.interface);
  EXPECT_NEAR(own, 9.78e3, 0.005e3);
  drivers::InterfaceDefinition weaker = t.interface;
  weaker.parameters.M_c = std::tan(std::atan(weaker.parameters.M_c) - 5.0 * M_PI / 180.0);
  EXPECT_LT(calibration::model_pullout_value(t, weaker), 0.9 * own);
  EXPECT_DOUBLE_EQ(calibration::pullout_display_value("peak_resistance", own), own * 1e-3);
  EXPECT_EQ(calibration::pullout_display_unit("critical_displacement"), "mm");
}

// A cyclic case gives its degradation factor; a monotonic one has none to give.
TEST(PulloutTarget, CyclicQuantitiesNeedACyclicCase) {
  const calibration::PulloutTarget t = target("cyclic_R-34-A20.yaml", "degradation_factor");
  const double f = calibration::model_pullout_value(t, t.interface);
  EXPECT_GT(f, 0.2);
  EXPECT_LT(f, 0.5);
  calibration::PulloutTarget m = target("pullout_rough_34.yaml", "peak_resistance");
  m.quantity = "degradation_factor";
  EXPECT_THROW(calibration::model_pullout_value(m, m.interface), std::runtime_error);
}

}  // namespace
