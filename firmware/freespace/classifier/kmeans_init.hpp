// The "K-Mean algorithm" the paper starts EM from (section 2.2.2): k-means++
// seeding (Arthur and Vassilvitskii, 2007: each new centre is a sample drawn
// with probability proportional to its squared distance to the nearest centre
// so far) followed by a few Lloyd iterations. Seeded through base::Random, so
// a seed gives the same centres on every machine.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "base/random.hpp"
#include "freespace/classifier/gaussian_mixture.hpp"

namespace autochroma::freespace {

struct KMeansResult {
  Eigen::MatrixXd centres;  // d x k
  std::vector<int> labels;  // nearest centre of each sample
  int iterations = 0;       // Lloyd iterations run
};

// Preconditions (checked by the callers that take user input): 1 <= k <= N.
// Stops after `lloyd_iterations` or when no label changes. A cluster that
// empties keeps its previous centre. If every sample coincides with a chosen
// centre (identical pixels), further centres are drawn uniformly.
KMeansResult kmeansPlusPlus(const SampleMatrix& samples, int k, int lloyd_iterations,
                            base::Random& rng);

}  // namespace autochroma::freespace
