// The robot's parameter table: every spec of wire::robotParamSpecs() bound by
// name to the field it sets. Colour learning's (Algorithm 1 and 2, the colour
// map, eq. 5's planner weights) bind to the structs a colour-learning run is
// built from; free space's (FS_*) to the trainer settings of a free-space run.
// It lives in the app because it needs both runs' structs.
//
// A run copies these structs when it starts (its context keeps its own copy),
// so a PARAM_SET during a run is persisted at once and takes effect at the
// next run that reads it: FS_* at the next `freespace`, the others at the
// next `run`. The exception is AUTO_RELEARN (issue 27), which an operator
// turns off because of what the robot is doing now: its set also reaches the
// running robot at once, through LiveParamHooks.
#pragma once

#include <functional>

#include "color_learning/robot_context.hpp"
#include "freespace/trainer.hpp"
#include "planning/planner.hpp"
#include "telemetry/param_table.hpp"

namespace autochroma::app {

// The fields the table points into; they must outlive it.
struct RobotTunables {
  color_learning::ColorLearningParams learning;
  planning::PlannerWeights weights;
  freespace::TrainerSettings free_space;
};

// What a set changes at once in a run going on, besides the field. Called
// on every accepted set (a parameter file's load included); empty: nothing.
struct LiveParamHooks {
  std::function<void(bool)> auto_relearn;
};

// Copies the table's fields (and only those) from `tunables` into the
// structs a run is built from, which hold other settings too.
void applyTunables(const RobotTunables& tunables, color_learning::ColorLearningParams& learning,
                   planning::PlannerWeights& weights);
void applyFreeSpaceTunables(const RobotTunables& tunables, freespace::TrainerSettings& settings);

// One binding for every spec, by name.
std::vector<telemetry::NamedBinding> robotParamBindings(RobotTunables& tunables,
                                                        LiveParamHooks hooks = {});

// Throws std::logic_error if specs and bindings disagree (a bug here, which
// the tests catch).
telemetry::ParamTable robotParamTable(RobotTunables& tunables, LiveParamHooks hooks = {});

}  // namespace autochroma::app
