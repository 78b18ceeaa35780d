// Temperature and pressure histories: tables and generated thermal cycles as load stages.
#pragma once

#include <string>
#include <vector>

#include "pipeline/load_stage.hpp"

namespace aspi::pipeline {

/// One row of a history table: the targets reached at the end of the row (SI).
struct LoadHistoryRow {
  std::string label;      ///< time or step label as written ("2 h", "start-up"), for the log
  double dT = 0.0;        ///< temperature change from installation (K)
  double pressure = 0.0;  ///< internal pressure (Pa), >= 0
};

/// Stages that move from `start`'s targets through the rows of a table, one stage of `steps`
/// increments per row (the ground factor stays at start's). A row that changes nothing from the
/// previous targets is skipped: the soil laws are rate-independent, so a hold changes nothing.
/// Cycles are numbered by number_cycles(). Throws std::invalid_argument for steps < 1, a
/// negative pressure or a non-finite value (naming the row).
std::vector<LoadStage> table_stages(const std::vector<LoadHistoryRow>& rows, int steps,
                                    const LoadStage& start = LoadStage{});

/// Generated start-up/shut-down cycles between two operating states (SI).
struct ThermalCycles {
  int count = 1;               ///< number of cycles N (-), >= 1
  double dT_low = 0.0;         ///< temperature change at shut-down (K)
  double dT_high = 0.0;        ///< temperature change in operation (K), > dT_low
  double pressure_low = 0.0;   ///< pressure at shut-down (Pa), >= 0
  double pressure_high = 0.0;  ///< pressure in operation (Pa), >= 0
  int steps_heat = 10;         ///< increments of each heat-up (-), >= 1
  int steps_cool = 10;         ///< increments of each cool-down (-), >= 1
  int steps_hold = 0;          ///< increments of a hold at operation (-), 0 for none
  void validate() const;       ///< throws std::invalid_argument naming the bad value
};

/// The stages of N cycles from `start`'s targets: if start is not at the shut-down state, a first
/// stage "to shut-down state" (cycle 0, steps_cool increments) brings it there; then, for
/// k = 1..N, "heat k" to (dT_high, pressure_high), an optional "hold k", and "cool k" back to
/// (dT_low, pressure_low), all with cycle = k. The ground factor stays at start's. A stage takes
/// about 48 bytes plus a short name (no heap for names under 16 characters), so 10^4 cycles are
/// about 2 MB.
std::vector<LoadStage> cycle_stages(const ThermalCycles& cycles, const LoadStage& start = {});

/// Numbers the load cycles of a stage list in place: a cycle starts at every stage whose
/// temperature rises after a fall (or the first rise); stages before the first rise get 0.
/// Stages that change no temperature keep the current cycle.
void number_cycles(std::vector<LoadStage>& stages, const LoadStage& start = LoadStage{});

}  // namespace aspi::pipeline
