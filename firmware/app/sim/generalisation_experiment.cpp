// `autochroma-lab experiment generalisation`: seed 000 says Gaussians
// generalise to minor illumination changes and histograms do not. Each model
// learns under the world's light; its map, and the ground-truth map, are
// scored on the test views under that light, dimmer, warmer and both. The
// plan is experiment_row_plan.cpp's; the tables generalisation_tables.hpp's.
#include "app/sim/experiment_runs.hpp"

namespace autochroma::app {

int generalisationExperiment(const ExperimentSetup& setup) {
  return rowExperiment("generalisation", setup);
}

}  // namespace autochroma::app
