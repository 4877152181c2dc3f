// What `run --record` and `replay` both say about a run besides the HAL's
// calls (proto/record.proto): the learning parameters by name, exactly as
// the run used them, and the colour map's fingerprint.
#pragma once

#include <string>
#include <vector>

#include "app/learning_run.hpp"
#include "base/expected.hpp"
#include "color_learning/robot_context.hpp"
#include "planning/planner.hpp"
#include "record.pb.h"
#include "vision/color_map.hpp"

namespace autochroma::app {

// This build's version (the project's), as a recording's header carries it.
const char* firmwareVersion();

// Every robot parameter (robot_params.cpp's table) with its value in
// `params` and `weights`.
record::RecordParams paramsRecord(const color_learning::ColorLearningParams& params,
                                  const planning::PlannerWeights& weights);
// Sets the recorded values into `params` and `weights`, bit for bit, and
// nothing else. A name this firmware does not know is an error.
base::Status applyParamsRecord(const record::RecordParams& recorded,
                               color_learning::ColorLearningParams& params,
                               planning::PlannerWeights& weights);

// A resumed run's restored colours and plan-from pose, into the header and
// back (RunOptions::restored, plan_from). `names` are the world's colours.
void putRestored(const RunOptions& options, const std::vector<std::string>& names,
                 record::RecordHeader& header);
base::Status takeRestored(const record::RecordHeader& header, RunOptions& options);

// SHA-256, in hex, of the map as colormap.bin holds it.
std::string colorMapSha256(const vision::ColorMap& map);

}  // namespace autochroma::app
