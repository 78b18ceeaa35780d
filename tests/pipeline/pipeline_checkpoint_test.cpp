// Checkpoint and restart of a pipeline analysis: an interrupted run resumes to the same answer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "core/content_hash.hpp"
#include "interface/cns_interface_model.hpp"
#include "interface_section_spring.hpp"
#include "pipeline/pipeline_analysis.hpp"

namespace {

using namespace aspi::pipeline;

/// A heat-cool-heat programme on an interface-section axial law (stateful, path dependent) with
/// bilinear lateral springs under a transverse step: every kind of committed state matters.
PipelineSetup cyclic_setup() {
  PipelineSetup s;
  s.length = 20.0;
  s.elements = 20;
  const aspi::pipeline::testing::InterfaceSections sections;
  s.axial = sections.springs();
  s.lateral = [](double) { return std::make_unique<BilinearSpring>(2e4, 5e-3, 2e4); };
  s.vertical = [](double) { return std::make_unique<LinearSpring>(1e6); };
  s.ground = {GroundMovement::Kind::step, 1, 10.0, 0.0, 0.02};
  // Heat-up 3 repeats the loads of heat-up 2 step for step: it starts from their increments.
  s.stages = {LoadStage{"heat", 40.0, 0.0, 0.5, 3}, LoadStage{"cool", 0.0, 0.0, 1.0, 3},
              LoadStage{"heat again", 40.0, 0.0, 1.0, 3}, LoadStage{"cool again", 0.0, 0.0, 1.0, 3},
              LoadStage{"heat 3", 40.0, 0.0, 1.0, 3}};
  return s;
}

std::string temp_file(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          (name + "_" + std::to_string(::getpid()) + ".ckpt"))
      .string();
}

void expect_same_run(const PipelineAnalysis& a, const PipelineAnalysis& b) {
  ASSERT_EQ(a.history().size(), b.history().size());
  for (std::size_t i = 0; i < a.history().size(); ++i) {
    EXPECT_EQ(a.history()[i].stage, b.history()[i].stage);
    EXPECT_EQ(a.history()[i].newton_iterations, b.history()[i].newton_iterations);
    EXPECT_DOUBLE_EQ(a.history()[i].N_min, b.history()[i].N_min);
    EXPECT_DOUBLE_EQ(a.history()[i].ux_start, b.history()[i].ux_start);
  }
  if (a.rank() != 0) return;
  ASSERT_EQ(a.profile().x.size(), b.profile().x.size());
  for (std::size_t i = 0; i < a.profile().x.size(); ++i) {
    EXPECT_DOUBLE_EQ(a.profile().u[i].ux, b.profile().u[i].ux);
    EXPECT_DOUBLE_EQ(a.profile().u[i].uy, b.profile().u[i].uy);
    EXPECT_DOUBLE_EQ(a.profile().r_x[i], b.profile().r_x[i]);
    EXPECT_DOUBLE_EQ(a.profile().r_y[i], b.profile().r_y[i]);
  }
}

TEST(PipelineCheckpoint, InterruptedRunResumesToTheSameAnswer) {
  PipelineAnalysis reference(cyclic_setup());
  reference.run();

  const std::string file = temp_file("aspi_pipeline_interrupted");
  // Inside the second stage, and inside the last (whose steps start from held increments).
  for (const int stop : {5, 14}) {
    std::string extra_seen;
    {
      PipelineAnalysis first(cyclic_setup());
      first.set_checkpoint(file, 1e9);  // only on the stop request
      int steps = 0;
      first.set_stop_request([&steps, stop] { return ++steps == stop; });
      first.set_checkpoint_extra([] { return std::string("accumulators"); }, nullptr);
      EXPECT_THROW(first.run(), PipelineAnalysis::Interrupted);
      EXPECT_EQ(first.history().size(), static_cast<std::size_t>(stop));
    }
    PipelineAnalysis resumed(cyclic_setup());
    resumed.resume_from(file);
    resumed.set_checkpoint_extra(nullptr, [&extra_seen](const std::string& s) { extra_seen = s; });
    resumed.run();
    EXPECT_TRUE(resumed.resumed());
    EXPECT_EQ(extra_seen, "accumulators");
    expect_same_run(reference, resumed);
  }
  std::remove(file.c_str());
}

TEST(PipelineCheckpoint, PeriodicCheckpointOfAKilledRunResumes) {
  // Interval 0 writes after every increment: the file always holds the last converged state,
  // as it would when the process is killed. A copy taken after increment 4 stands for the kill.
  PipelineAnalysis reference(cyclic_setup());
  reference.run();
  const std::string file = temp_file("aspi_pipeline_periodic");
  const std::string killed = temp_file("aspi_pipeline_killed");
  {
    PipelineAnalysis first(cyclic_setup());
    first.set_checkpoint(file, 0.0);
    int steps = 0;
    first.set_observer([&](const StepRecord&, const Profile&) {
      if (++steps == 4 && first.rank() == 0)
        std::filesystem::copy_file(file, killed, std::filesystem::copy_options::overwrite_existing);
    });
    first.run();
  }
  PipelineAnalysis resumed(cyclic_setup());
  resumed.resume_from(killed);
  resumed.run();
  expect_same_run(reference, resumed);
  std::remove(file.c_str());
  std::remove(killed.c_str());
}

TEST(PipelineCheckpoint, PlasticSteelAndLargeDisplacementsResume) {
  // Fibre states (bilinear steel, yielded by a 60 K rise of a restrained pressurised pipe) and
  // the moderate-rotation geometry under a transverse step travel through the checkpoint too.
  auto plastic = [] {
    PipelineSetup s = cyclic_setup();
    s.steel.kind = SteelLaw::Kind::bilinear;
    s.steel.sigma_y = 250e6;
    s.steel.sigma_u = 300e6;
    s.geometry = PipelineSetup::Geometry::nonlinear;
    s.fixed_start.fill(true);
    s.fixed_end.fill(true);
    s.stages = {LoadStage{"heat", 120.0, 5e6, 0.5, 3}, LoadStage{"cool", 0.0, 5e6, 1.0, 3}};
    return s;
  };
  PipelineAnalysis reference(plastic());
  reference.run();
  const std::string file = temp_file("aspi_pipeline_plastic");
  {
    PipelineAnalysis first(plastic());
    first.set_checkpoint(file, 1e9);
    first.set_max_increments(4);
    EXPECT_THROW(first.run(), PipelineAnalysis::Interrupted);
  }
  PipelineAnalysis resumed(plastic());
  resumed.resume_from(file);
  resumed.run();
  expect_same_run(reference, resumed);
  if (reference.rank() == 0) {
    // Yielded: the von Mises stress reached the (hardening) yield surface during the heat-up.
    double vm = 0.0;
    for (const StepRecord& r : reference.history()) vm = std::max(vm, r.sigma_vm_max);
    EXPECT_GT(vm, 250e6);
    for (std::size_t i = 0; i < reference.profile().N.size(); ++i)
      EXPECT_DOUBLE_EQ(reference.profile().N[i], resumed.profile().N[i]);
  }
  std::remove(file.c_str());
}

TEST(PipelineCheckpoint, PrescribedEndMovementResumesToTheSameAnswer) {
  // The end's prescribed movement follows the stage's ground factor: nothing of it is stored,
  // and a run stopped inside a stage resumes on the same path (reactions included).
  auto moved = [] {
    PipelineSetup s = cyclic_setup();
    s.fixed_end = {true, true, false, false, false, false};
    s.prescribed_end = {0.01, -0.02, 0, 0, 0, 0};
    return s;
  };
  PipelineAnalysis reference(moved());
  reference.run();
  const std::string file = temp_file("aspi_pipeline_moved_end");
  {
    PipelineAnalysis first(moved());
    first.set_checkpoint(file, 1e9);
    first.set_max_increments(4);  // inside the second stage (ground factor 0.5 -> 1)
    EXPECT_THROW(first.run(), PipelineAnalysis::Interrupted);
  }
  PipelineAnalysis resumed(moved());
  resumed.resume_from(file);
  resumed.run();
  expect_same_run(reference, resumed);
  if (reference.rank() == 0) {
    EXPECT_DOUBLE_EQ(reference.profile().u.back().ux, 0.01);  // ground factor 1 at the end
    EXPECT_DOUBLE_EQ(reference.profile().u.back().uy, -0.02);
    for (int c = 0; c < 6; ++c)
      EXPECT_DOUBLE_EQ(reference.profile().reaction_end[c], resumed.profile().reaction_end[c]);
    EXPECT_NE(reference.profile().reaction_end[0], 0.0);
    // The last record of the history carries the same support forces (history.csv).
    for (int c = 0; c < 3; ++c)
      EXPECT_DOUBLE_EQ(reference.history().back().reaction_end[c],
                       reference.profile().reaction_end[c]);
  }
  std::remove(file.c_str());
}

TEST(PipelineCheckpoint, RefusesACheckpointOfAnotherProgramme) {
  const std::string file = temp_file("aspi_pipeline_other");
  {
    PipelineAnalysis first(cyclic_setup());
    first.set_checkpoint(file, 0.0);
    first.run();
  }
  PipelineSetup other = cyclic_setup();
  other.elements = 10;
  PipelineAnalysis resumed(other);
  resumed.resume_from(file);
  EXPECT_THROW(resumed.run(), std::invalid_argument);
  PipelineAnalysis missing(cyclic_setup());
  missing.resume_from(file + ".missing");
  EXPECT_THROW(missing.run(), std::invalid_argument);
  // The same mesh and stages with another ground movement, end condition, pipe or input file:
  // each is refused, naming what must agree.
  std::vector<PipelineSetup> changed(5, cyclic_setup());
  changed[0].ground = {GroundMovement::Kind::step, 1, 10.0, 0.0, 0.021};
  changed[1].fixed_end[1] = true;
  changed[2].prescribed_start[3] = 1e-3;  // torsion, held at the start
  changed[3].pipe.t *= 1.1;
  changed[4].input_digest = "another case file";
  for (std::size_t k = 0; k < changed.size(); ++k) {
    PipelineAnalysis other_input(changed[k]);
    other_input.resume_from(file);
    try {
      other_input.run();
      ADD_FAILURE() << "change " << k << " was resumed";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("other inputs"), std::string::npos) << e.what();
    }
  }
  std::remove(file.c_str());
}

/// The checkpoint's bytes with one value changed and the checksum sealed anew: content that
/// only a crafted file can hold (aspi never writes it) must still be refused, not read.
std::vector<char> resealed(std::vector<char> bytes, std::size_t offset, const void* value,
                           std::size_t size) {
  const std::size_t body = bytes.size() - sizeof(std::uint64_t);
  std::memcpy(bytes.data() + offset, value, size);
  const std::uint64_t sum = aspi::core::fnv1a64_bytes(bytes.data(), body);
  std::memcpy(bytes.data() + body, &sum, sizeof sum);
  return bytes;
}

TEST(PipelineCheckpoint, TwoRunsStoppedAtTheSameStepWriteTheSameBytes) {
  // No padding or other unset bytes: equal states give equal files (and checksums).
  std::vector<std::vector<char>> files;
  for (int run = 0; run < 2; ++run) {
    const std::string file = temp_file("aspi_pipeline_bytes_" + std::to_string(run));
    {
      PipelineAnalysis a(cyclic_setup());
      a.set_checkpoint(file, 1e9);
      int steps = 0;
      a.set_stop_request([&steps] { return ++steps == 8; });
      EXPECT_THROW(a.run(), PipelineAnalysis::Interrupted);
    }
    std::ifstream in(file, std::ios::binary);
    files.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    std::remove(file.c_str());
  }
  ASSERT_GT(files[0].size(), 1000u);
  EXPECT_TRUE(files[0] == files[1]);
}

TEST(PipelineCheckpoint, RefusesSealedContentThatNoRunCouldHaveWritten) {
  const std::string file = temp_file("aspi_pipeline_sealed");
  {
    PipelineAnalysis first(cyclic_setup());
    first.set_checkpoint(file, 1e9);
    int steps = 0;
    first.set_stop_request([&steps] { return ++steps == 8; });  // inside "heat again"
    EXPECT_THROW(first.run(), PipelineAnalysis::Interrupted);
  }
  std::ifstream in(file, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  // Layout (format 5): magic (8 bytes), the inputs' fingerprint (4 x 8), the load position
  // (stage int32, lambda, dl, step int32, dl_last: 32 bytes), then arrays as a count (8) and
  // their values: the solution, the previous one, the repeated steps' loads and their
  // increments, the node blocks.
  const std::size_t at = 8 + 32;
  const std::size_t solution = at + 32 + 8;
  const int stage = 7;  // the programme has 5 stages
  const double nan = std::nan("");
  const double block = 1e300;  // the first node block's length
  const std::size_t n_x = 6 * 21;
  auto count_at = [&bytes](std::size_t offset) {
    std::uint64_t n = 0;
    std::memcpy(&n, bytes.data() + offset, sizeof n);
    return static_cast<std::size_t>(n);
  };
  const std::size_t repeat_loads = solution + 8 * n_x + 8 + 8 * n_x;
  ASSERT_EQ(count_at(repeat_loads), 6u * 2) << "the two steps of \"heat again\" so far are held";
  const std::size_t repeat_dx = repeat_loads + 8 + 8 * count_at(repeat_loads);
  ASSERT_EQ(count_at(repeat_dx), 2 * n_x);
  const std::size_t springs = repeat_dx + 8 + 8 * count_at(repeat_dx) + 8;
  struct Case {
    std::size_t offset;
    const void* value;
    std::size_t size;
    const char* message;
  };
  for (const Case& c : {Case{at, &stage, sizeof stage, "outside this analysis's stages"},
                        Case{solution + 8 * 5, &nan, sizeof nan, "not finite in the solution"},
                        Case{repeat_dx + 8 + 8 * 3, &nan, sizeof nan,
                             "not finite in the repeated steps' increments"},
                        Case{springs, &block, sizeof block, "a block length of"}}) {
    const std::vector<char> crafted = resealed(bytes, c.offset, c.value, c.size);
    std::ofstream(file, std::ios::binary | std::ios::trunc)
        .write(crafted.data(), static_cast<std::streamsize>(crafted.size()));
    PipelineAnalysis resumed(cyclic_setup());
    resumed.resume_from(file);
    try {
      resumed.run();
      ADD_FAILURE() << "resumed from a checkpoint with " << c.message;
    } catch (const PipelineAnalysis::CheckpointRefused& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
  std::remove(file.c_str());
}

}  // namespace
