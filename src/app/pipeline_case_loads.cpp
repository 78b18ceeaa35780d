// Pipeline case reader, the loads: ground-movement patterns and load stages.
#include <string>

#include "app/pipeline_case_parts.hpp"
#include "core/dimension.hpp"
#include "core/quantity.hpp"

namespace aspi::app {

namespace dim = core::dim;

pipeline::GroundMovement read_ground(const io::InputNode& loads, double length) {
  pipeline::GroundMovement g;
  const auto node = loads.find("ground_movement");
  if (!node) return g;
  const io::InputNode& n = *node;
  const std::string type = n.choice("type", {"longitudinal_block", "transverse_step"});
  if (type == "longitudinal_block") {
    n.expect_keys({"type", "start", "length", "displacement"});
    g.kind = pipeline::GroundMovement::Kind::block;
    g.component = 0;
    g.x_start = n.quantity_in("start", dim::length, 0.0, length, true, false);
    const double l = n.quantity_in("length", dim::length, 0.0, length, false, true);
    g.x_end = g.x_start + l;
    if (g.x_end > length * (1.0 + 1e-12))
      n.fail("length", "the block ends at " + core::format_quantity(g.x_end, "m") +
                           ", beyond the pipe's length " + core::format_quantity(length, "m"));
  } else {
    n.expect_keys({"type", "chainage", "direction", "displacement"});
    g.kind = pipeline::GroundMovement::Kind::step;
    g.component = n.choice("direction", {"lateral", "vertical"}) == "lateral" ? 1 : 2;
    g.x_start = n.quantity_in("chainage", dim::length, 0.0, length, false, false);
  }
  g.delta = n.quantity_in("displacement", dim::length, -100.0, 100.0);
  if (g.delta == 0.0) n.fail("displacement", "must not be 0 (leave ground_movement out)");
  return g;
}

std::vector<pipeline::LoadStage> read_stages(const io::InputNode& loads,
                                             const pipeline::GroundMovement& ground) {
  const io::InputNode list = loads.at("stages");
  if (!list.is_sequence() || list.size() == 0)
    loads.fail("stages", "must be a non-empty list of load stages");
  std::vector<pipeline::LoadStage> stages;
  pipeline::LoadStage previous;  // targets carry over from stage to stage
  bool moves_ground = false;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const io::InputNode s = list[i];
    if (!s.is_map()) list[i].fail("", "a load stage must be a mapping");
    s.expect_keys({"name", "temperature_change", "pressure", "ground_factor", "steps"});
    if (!s.has("temperature_change") && !s.has("pressure") && !s.has("ground_factor"))
      s.fail("", "a load stage needs temperature_change, pressure or ground_factor");
    pipeline::LoadStage stage = previous;
    stage.name = s.text_or("name", "stage " + std::to_string(i + 1));
    if (s.has("temperature_change"))
      stage.dT = s.quantity_in("temperature_change", dim::temperature_difference, -500.0, 500.0);
    if (s.has("pressure")) stage.pressure = s.quantity_in("pressure", dim::pressure, 0.0, 1e9);
    if (s.has("ground_factor")) {
      if (ground.kind == pipeline::GroundMovement::Kind::none)
        s.fail("ground_factor", "there is no loads.ground_movement to scale");
      stage.ground_factor = s.number_in("ground_factor", -10.0, 10.0);
    }
    stage.steps = s.integer_or("steps", 10);
    if (stage.steps < 1 || stage.steps > 100000)
      s.fail("steps", "must be an integer in [1, 100000]; got " + s.text("steps"));
    moves_ground = moves_ground || stage.ground_factor != 0.0;
    stages.push_back(stage);
    previous = stage;
  }
  if (ground.kind != pipeline::GroundMovement::Kind::none && !moves_ground)
    loads.fail("ground_movement", "no stage applies it (give a stage `ground_factor: 1`)");
  return stages;
}

}  // namespace aspi::app
