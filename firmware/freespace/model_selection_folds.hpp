// Cross-validation folds over labelled views, cut by where along the route
// each view was taken. Neighbouring views overlap: a bird-eye view covers
// 8 m x 8 m of floor and views are kept every metre or two, so a view held
// out beside its own neighbours in training is nearly seen already, and a Θ
// chosen on it is chosen too tight. Contiguous blocks hold out a stretch of
// the route at a time, which is what the test views are: floor from
// elsewhere.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "base/expected.hpp"

namespace autochroma::freespace {

struct Fold {
  std::vector<size_t> train;     // indices of the views the fold's model is fitted on
  std::vector<size_t> held_out;  // indices of the views it is scored on, one stretch of route
};

// Orders the views by route_m (ties keep their order) and cuts them into
// `folds` contiguous blocks whose sizes differ by at most one; each block is
// held out once. The blocks are disjoint and together hold every view.
// `gap_views` more views either side of a block are left out of its training
// too, so that the views bordering the stretch do not leak it. Errors name the
// argument: fewer than 2 folds, more folds than views, a route_m that is not
// finite, a negative gap, or a gap that leaves a fold nothing to train on.
base::Expected<std::vector<Fold>> routeBlockFolds(std::span<const double> route_m, int folds,
                                                  int gap_views = 0);

}  // namespace autochroma::freespace
