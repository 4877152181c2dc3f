// The robot's parameter table: every tunable of colour learning (Algorithm 1
// and 2, the colour map, eq. 5's planner weights) bound to the structs a run
// is built from, plus the free-space classifiers' parameters, stored until
// that module exists (issue 7).
//
// A run copies these structs when it starts (RobotContext keeps its own
// copy), so a PARAM_SET during a run takes effect at the next run; it is
// persisted at once.
#pragma once

#include "color_learning/robot_context.hpp"
#include "planning/planner.hpp"
#include "telemetry/param_table.hpp"

namespace autochroma::telemetry {

// The fields the table points into; they must outlive it.
struct RobotTunables {
  color_learning::ColorLearningParams learning;
  planning::PlannerWeights weights;
};

// Copies the table's fields (and only those) from `tunables` into the
// structs a run is built from, which hold other settings too.
void applyTunables(const RobotTunables& tunables, color_learning::ColorLearningParams& learning,
                   planning::PlannerWeights& weights);

// Throws std::logic_error if the table itself is inconsistent (a bug here).
ParamTable robotParamTable(RobotTunables& tunables);

}  // namespace autochroma::telemetry
