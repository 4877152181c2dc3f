// `autochroma-lab experiment camera-ablation` (issue 23): GaussHist in the lab
// and the corridors with the camera's defects all off, each alone on an ideal
// camera, and all on, so that each defect's cost is seen on its own. The plan
// (the variants and the world each learns in) is experiment_row_plan.cpp's;
// the tables camera_ablation_tables.hpp's.
#include "app/sim/experiment_runs.hpp"

namespace autochroma::app {

int cameraAblationExperiment(const ExperimentSetup& setup) {
  return rowExperiment("camera-ablation", setup);
}

}  // namespace autochroma::app
