// `run --hal sim`: the firmware's loop on the simulated legged robot, traced
// with the simulator's truth when asked (--trace), and judged at the end: the
// learnt map's segmentation of the world's test views against ground truth,
// a map from ground-truth labels as the paper's hand-labelled baseline, and
// the walk to the test points localising with each (report.json, report.md,
// segmented.png).
#pragma once

#include "app/run_backend.hpp"

namespace autochroma::app {

RunBackend& simRunBackend();

}  // namespace autochroma::app
