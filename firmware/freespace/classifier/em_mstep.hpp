// The M-step of EM (em_fit.hpp): a mixture's weights, means and full
// covariances from the responsibility-weighted sums of one pass over the
// samples (em_pass.hpp), with the covariance floor added to each diagonal.
//
// A component whose responsibilities all vanish (mass <= N ε, OpenCV's
// threshold) is parked at the mean and covariance of all the samples with
// weight N_k / N (about 0), so it stays finite and can pick samples up again.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "freespace/classifier/sample_matrix.hpp"

namespace autochroma::freespace {

// The mean and covariance of all the samples (centred in a second pass).
struct SampleMoments {
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;
};
SampleMoments sampleMoments(const SampleMatrix& samples);

// What GaussianMixture::fromParameters takes.
struct MixtureParameters {
  Eigen::VectorXd weights;
  Eigen::MatrixXd means;  // d x K
  std::vector<Eigen::MatrixXd> covariances;
};

// `sums`: momentRows(d) x K from EmPass, of samples centred on all.mean;
// `samples`: N, how many were summed.
MixtureParameters mStep(const Eigen::MatrixXd& sums, Eigen::Index samples, double covariance_floor,
                        const SampleMoments& all);

}  // namespace autochroma::freespace
