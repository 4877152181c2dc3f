// The picture of `experiment illumination`: accuracy over robot time around
// the change, one panel per schedule (its first trial): the robot's map, the
// map it had before the change (frozen), and the ground-truth map under the
// new light with the 97 % line recovery is judged by. The change's start and
// end are marked, and every relearning that began.
#pragma once

#include <vector>

#include "app/sim/illumination_trial.hpp"
#include "vision/visualize.hpp"

namespace autochroma::app {

vision::RgbImage drawAccuracyOverTime(const std::vector<const IlluminationTrial*>& trials);

}  // namespace autochroma::app
