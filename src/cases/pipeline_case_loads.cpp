// Pipeline case reader, the loads: ground-movement patterns, load stages and temperature and
// pressure histories (tables or generated cycles).
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cases/pipeline_case_parts.hpp"
#include "cases/pipeline_case_schema.hpp"
#include "core/dimension.hpp"
#include "core/quantity.hpp"
#include "io/input_file.hpp"
#include "pipeline/load_history.hpp"

namespace aspi::cases {

namespace dim = core::dim;

namespace {

using Kind = pipeline::GroundPattern::Kind;

/// A section of the pipeline-case schema (pipeline_case_schema.cpp): its keys and choices.
const io::InputSection& schema(const std::string& path) {
  return pipeline_case_schema().section(path);
}

int direction_of(const io::InputNode& n, const std::vector<std::string>& allowed) {
  const std::string d = n.choice("direction", allowed);
  return d == "axial" ? 0 : (d == "lateral" ? 1 : 2);
}

/// `start` and `length` (or `width`) of a zone inside the pipe.
void read_zone_extent(const io::InputNode& n, const std::string& extent, double length,
                      pipeline::GroundPattern& g) {
  const io::InputSection& section = schema("loads.ground_movement");
  g.x_start = section.read_in(n, "start", {0.0, length, true, false});
  const double l = section.read_in(n, extent, {0.0, length, false, true});
  g.x_end = g.x_start + l;
  if (g.x_end > length * (1.0 + 1e-12))
    n.fail(extent, "the zone ends at " + core::format_quantity(g.x_end, "m") +
                       ", beyond the pipe's length " + core::format_quantity(length, "m"));
}

Kind read_shape(const io::InputNode& n) {
  if (!n.has("shape")) return Kind::cosine;
  return schema("loads.ground_movement").choice(n, "shape") == "half_sine" ? Kind::half_sine
                                                                           : Kind::cosine;
}

double read_displacement(const io::InputNode& n, const std::string& key) {
  const double d = schema("loads.ground_movement").read(n, key);
  if (d == 0.0) n.fail(key, "must not be 0 (leave the pattern out)");
  return d;
}

/// A list of values of `key`, each a quantity of `dimension`, at least 2, strictly increasing.
std::vector<double> read_axis(const io::InputNode& n, const std::string& key,
                              const core::Dimension& dimension) {
  const io::InputNode list = n.at(key);
  if (!list.is_sequence() || list.size() < 2) n.fail(key, "must be a list of at least 2 values");
  std::vector<double> v;
  for (std::size_t i = 0; i < list.size(); ++i) {
    v.push_back(dimension == dim::dimensionless ? list[i].as_number()
                                                : list[i].as_quantity(dimension));
    if (i > 0 && !(v[i] > v[i - 1])) list[i].fail("", "values must increase strictly");
  }
  return v;
}

pipeline::GroundPattern read_table(const io::InputNode& n, double length) {
  pipeline::GroundPattern g;
  g.kind = Kind::table;
  g.component = direction_of(n, {"axial", "lateral", "vertical"});
  g.table_x = read_axis(n, "chainage", dim::length);
  if (g.table_x.front() < 0.0 || g.table_x.back() > length * (1.0 + 1e-12))
    n.fail("chainage",
           "chainages must lie inside the pipe [0, " + core::format_quantity(length, "m") + "]");
  g.table_factor = read_axis(n, "load_factor", dim::dimensionless);
  const io::InputNode rows = n.at("displacement");
  if (!rows.is_sequence() || rows.size() != g.table_factor.size())
    n.fail("displacement", "must be a list of " + std::to_string(g.table_factor.size()) +
                               " rows, one per load factor");
  // Each value in the scalar displacement's range (zeros allowed: a table holds the ground at
  // rest too).
  const io::ValueRange range = schema("loads.ground_movement").range("displacement");
  for (std::size_t j = 0; j < rows.size(); ++j) {
    const io::InputNode row = rows[j];
    if (!row.is_sequence() || row.size() != g.table_x.size())
      row.fail("", "must be a list of " + std::to_string(g.table_x.size()) +
                       " displacements, one per chainage");
    for (std::size_t i = 0; i < row.size(); ++i)
      g.values.push_back(row[i].as_quantity_in(dim::length, range));
  }
  return g;
}

pipeline::GroundPattern read_pattern(const io::InputNode& n, double length) {
  if (!n.is_map()) n.fail("", "a ground movement pattern must be a mapping with a `type:`");
  const io::InputSection& section = schema("loads.ground_movement");
  const std::string type = section.choice(n, "type");
  section.expect_keys(n, type);
  pipeline::GroundPattern g;
  if (type == "longitudinal_block" || type == "longitudinal_ramp") {
    g.kind = type == "longitudinal_block" ? Kind::block : Kind::ramp;
    read_zone_extent(n, "length", length, g);
    g.delta = read_displacement(n, "displacement");
  } else if (type == "longitudinal_sinusoidal") {
    g.kind = read_shape(n);
    read_zone_extent(n, "length", length, g);
    g.delta = read_displacement(n, "displacement");
  } else if (type == "transverse_block" || type == "transverse_distributed") {
    if (type == "transverse_block" && n.has("shape"))
      n.fail("shape", "a transverse_block is uniform; use transverse_distributed for a shape");
    g.kind = type == "transverse_block" ? Kind::block : read_shape(n);
    g.component = direction_of(n, {"lateral", "vertical"});
    read_zone_extent(n, "width", length, g);
    g.delta = read_displacement(n, "displacement");
  } else if (type == "transverse_step") {
    g.kind = Kind::step;
    g.component = direction_of(n, {"lateral", "vertical"});
    g.x_start = n.quantity_in("chainage", dim::length, 0.0, length, false, false);
    g.delta = read_displacement(n, "displacement");
  } else if (type == "fault_crossing") {
    const io::InputSection& section = schema("loads.ground_movement");
    g.kind = Kind::fault;
    g.x_start = n.quantity_in("chainage", dim::length, 0.0, length, false, false);
    g.delta = section.read(n, "offset");
    g.angle = section.read(n, "crossing_angle");
    g.width = section.read_in(n, "width", {0.0, length, false, true});
    g.vertical = section.read_or(n, "vertical_offset", 0.0);
    if (g.delta == 0.0 && g.vertical == 0.0)
      n.fail("offset", "the fault needs an offset (or a vertical_offset) other than 0");
    if (g.x_start - 0.5 * g.width < 0.0 || g.x_start + 0.5 * g.width > length * (1.0 + 1e-12))
      n.fail("width", "the fault zone (chainage +- width/2) must lie inside the pipe");
  } else {
    g = read_table(n, length);
  }
  try {
    g.validate(length);
  } catch (const std::invalid_argument& e) {
    n.fail("", e.what());
  }
  return g;
}

/// Reads the CSV file of a history table: a header line, then `label, temperature change,
/// pressure` per line, each value with its unit ("2 h, 60 K, 10 MPa").
std::vector<pipeline::LoadHistoryRow> read_history_csv(const io::InputNode& table) {
  const std::filesystem::path file = table.path("file");
  std::istringstream in;
  try {
    in.str(io::read_input_file(file));
  } catch (const core::InputError& e) {
    table.fail("file", e.what());
  }
  std::vector<pipeline::LoadHistoryRow> rows;
  std::string line;
  int line_no = 0;
  auto trim = [](std::string s) {
    const auto a = s.find_first_not_of(" \t\r");
    const auto b = s.find_last_not_of(" \t\r");
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line_no == 1 || trim(line).empty() || trim(line)[0] == '#') continue;  // header
    std::vector<std::string> cells;
    std::vector<int> columns;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      cells.push_back(trim(line.substr(start, comma - start)));
      columns.push_back(static_cast<int>(start) + 1);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    const core::SourceLocation where{file.string(), line_no, 1};
    if (cells.size() != 3)
      throw core::InputError(where, table.key_path() + ".file",
                             "a history row needs 3 values (label, temperature_change, "
                             "pressure); got " +
                                 std::to_string(cells.size()));
    pipeline::LoadHistoryRow r;
    r.label = cells[0];
    const char* what[2] = {"temperature_change", "pressure"};
    const core::Dimension dims[2] = {dim::temperature_difference, dim::pressure};
    double v[2];
    for (int k = 0; k < 2; ++k) {
      try {
        v[k] = core::parse_quantity(cells[1 + k], dims[k]);
      } catch (const core::QuantityError& e) {
        throw core::InputError({file.string(), line_no, columns[1 + k]}, table.key_path() + ".file",
                               std::string(what[k]) + ": " + e.what());
      }
    }
    r.dT = v[0];
    r.pressure = v[1];
    if (!(r.pressure >= 0.0))
      throw core::InputError({file.string(), line_no, columns[2]}, table.key_path() + ".file",
                             "pressure must be >= 0");
    rows.push_back(r);
  }
  if (rows.empty()) table.fail("file", "holds no history rows");
  return rows;
}

std::vector<pipeline::LoadHistoryRow> read_history_rows(const io::InputNode& table) {
  if (table.has("file")) {
    if (table.has("rows")) table.fail("rows", "give either rows or file, not both");
    return read_history_csv(table);
  }
  const io::InputNode rows = table.at("rows");
  if (!rows.is_sequence() || rows.size() == 0)
    table.fail("rows", "must be a non-empty list of [label, temperature_change, pressure]");
  // The values of a stage's keys, in their ranges.
  const io::InputSection& stage = schema("loads.stages[]");
  std::vector<pipeline::LoadHistoryRow> out;
  out.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const io::InputNode row = rows[i];
    if (!row.is_sequence() || row.size() != 3)
      row.fail("",
               "a history row is [label, temperature_change, pressure], e.g. "
               "[2 h, 60 K, 10 MPa]");
    pipeline::LoadHistoryRow r;
    r.label = row[0].as_text();
    r.dT = row[1].as_quantity_in(dim::temperature_difference, stage.range("temperature_change"));
    r.pressure = row[2].as_quantity_in(dim::pressure, stage.range("pressure"));
    out.push_back(r);
  }
  return out;
}

/// Load increments a case may run in all: each keeps a row of history.csv in memory and in every
/// checkpoint, so the count is bounded before the stages are built (a cycles count of 1e6 with
/// 100000 steps each would otherwise be 2e11 increments).
constexpr double kMaxIncrements = 1e6;

std::string increments_message(double n) {
  return "gives " + core::format_number(n, 3) + " load increments; at most " +
         core::format_number(kMaxIncrements, 3) + " are allowed (fewer cycles or steps)";
}

/// Appends the stages of `loads.history` after `previous` (the last stage's targets).
void read_history(const io::InputNode& h, const pipeline::LoadStage& previous,
                  std::vector<pipeline::LoadStage>& stages) {
  schema("loads.history").expect_keys(h);
  if (h.has("cycles") == h.has("table"))
    h.fail("", "history needs exactly one of `cycles` or `table`");
  std::vector<pipeline::LoadStage> more;
  if (h.has("cycles")) {
    const io::InputNode c = h.at("cycles");
    const io::InputSection& section = schema("loads.history.cycles");
    section.expect_keys(c);
    pipeline::ThermalCycles tc;
    tc.count = section.read_integer(c, "count");
    tc.dT_low = section.read_or(c, "temperature_low", 0.0);
    tc.dT_high = section.read(c, "temperature_high");
    if (!(tc.dT_high > tc.dT_low))
      c.fail("temperature_high",
             "must be above temperature_low (" + core::format_quantity(tc.dT_low, "K") + ")");
    if (c.has("pressure")) {
      if (c.has("pressure_low") || c.has("pressure_high"))
        c.fail("pressure", "give either pressure or pressure_low and pressure_high");
      tc.pressure_low = tc.pressure_high = section.read(c, "pressure");
    } else {
      tc.pressure_low = section.read_or(c, "pressure_low", previous.pressure);
      tc.pressure_high = section.read_or(c, "pressure_high", tc.pressure_low);
    }
    tc.steps_heat = section.read_integer_or(c, "steps_heat", 10);
    tc.steps_cool = section.read_integer_or(c, "steps_cool", 10);
    tc.steps_hold = section.read_integer_or(c, "steps_hold", 0);
    const double increments =
        static_cast<double>(tc.count) * (tc.steps_heat + tc.steps_cool + tc.steps_hold);
    if (increments > kMaxIncrements) c.fail("count", increments_message(increments));
    more = pipeline::cycle_stages(tc, previous);
  } else {
    const io::InputNode t = h.at("table");
    const io::InputSection& section = schema("loads.history.table");
    section.expect_keys(t);
    const int steps = section.read_integer_or(t, "steps", 10);
    more = pipeline::table_stages(read_history_rows(t), steps, previous);
    if (more.empty()) t.fail("", "the table changes neither temperature nor pressure");
    // Cycles continue the numbering of the stages before (none of which are in cycles).
  }
  stages.insert(stages.end(), more.begin(), more.end());
}

}  // namespace

pipeline::GroundMovement read_ground(const io::InputNode& loads, double length) {
  pipeline::GroundMovement g;
  const auto node = loads.find("ground_movement");
  if (!node) return g;
  if (node->is_sequence()) {
    if (node->size() == 0) loads.fail("ground_movement", "must not be an empty list");
    for (std::size_t i = 0; i < node->size(); ++i) g.add(read_pattern((*node)[i], length));
  } else {
    g.add(read_pattern(*node, length));
  }
  return g;
}

std::vector<pipeline::LoadStage> read_stages(const io::InputNode& loads,
                                             const pipeline::GroundMovement& ground,
                                             bool moves_ends) {
  std::vector<pipeline::LoadStage> stages;
  pipeline::LoadStage previous;  // targets carry over from stage to stage
  bool moves_ground = false;
  if (!loads.has("stages") && !loads.has("history"))
    loads.fail("stages", "give load stages, a history, or both (stages run first)");
  if (loads.has("stages")) {
    const io::InputNode list = loads.at("stages");
    if (!list.is_sequence() || list.size() == 0)
      loads.fail("stages", "must be a non-empty list of load stages");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const io::InputNode s = list[i];
      if (!s.is_map()) list[i].fail("", "a load stage must be a mapping");
      const io::InputSection& section = schema("loads.stages[]");
      section.expect_keys(s);
      if (!s.has("temperature_change") && !s.has("pressure") && !s.has("ground_factor"))
        s.fail("", "a load stage needs temperature_change, pressure or ground_factor");
      pipeline::LoadStage stage = previous;
      stage.name = s.text_or("name", "stage " + std::to_string(i + 1));
      if (s.has("temperature_change")) stage.dT = section.read(s, "temperature_change");
      if (s.has("pressure")) stage.pressure = section.read(s, "pressure");
      if (s.has("ground_factor")) {
        if (ground.empty() && !moves_ends)
          s.fail("ground_factor",
                 "there is no loads.ground_movement nor prescribed end movement (ends:) to scale");
        stage.ground_factor = section.read(s, "ground_factor");
      }
      stage.steps = section.read_integer_or(s, "steps", 10);
      moves_ground = moves_ground || stage.ground_factor != 0.0;
      stages.push_back(stage);
      previous = stage;
    }
  }
  if (const auto h = loads.find("history")) read_history(*h, previous, stages);
  double increments = 0.0;
  for (const pipeline::LoadStage& stage : stages) increments += stage.steps;
  if (increments > kMaxIncrements)
    loads.fail(loads.has("history") ? "history" : "stages", increments_message(increments));
  if (!ground.empty() && !moves_ground)
    loads.fail("ground_movement", "no stage applies it (give a stage `ground_factor: 1`)");
  if (moves_ends && !moves_ground)
    loads.fail("stages",
               "no stage applies the prescribed end movement of `ends:` (it is scaled by the "
               "stages' ground_factor: give a stage `ground_factor: 1`)");
  return stages;
}

}  // namespace aspi::cases
