// Pixels drawn from a colour's model: the map-health monitor's reference for
// a colour whose samples the robot no longer has (one restored from a state
// directory). A Gaussian gives independent normal channels (eq. 2's model);
// a histogram picks an occupied bin by its count (eq. 4, unsmoothed) and a
// value uniformly inside it. Rounded and clamped to 8-bit pixel values.
#pragma once

#include <cstddef>
#include <vector>

#include "base/random.hpp"
#include "vision/color_model.hpp"
#include "vision/color_space.hpp"

namespace autochroma::learning {

// `n` draws; none for a colour with no model (or an empty histogram).
std::vector<vision::Color3> drawFromModel(const vision::ColorModel& model, size_t n,
                                          base::Random& rng);

}  // namespace autochroma::learning
