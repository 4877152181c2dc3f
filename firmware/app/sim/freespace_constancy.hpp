// `autochroma-lab experiment freespace-constancy` (issue 28, item 3): colour
// constancy against the paper's colour spaces under a lamp colour that
// changes between the training half and the test half of the route
// (freespace_constancy_trial.hpp for one trial, freespace_constancy_tables.hpp
// for the tables). Seeds 101 .. 100 + N: seeds 1-3 were used while the
// constancy and the world were being made, so the figures come from others.
// Writes DIR/freespace-constancy.md, .csv and .png (one test view classified
// in nRGB, gray-world and white-patch).
#pragma once

#include "app/sim/experiment_runs.hpp"

namespace autochroma::app {

int freeSpaceConstancyExperiment(const ExperimentSetup& setup);

}  // namespace autochroma::app
