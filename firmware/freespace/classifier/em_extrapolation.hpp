// Squared extrapolation of EM steps (SQUAREM's SqS3: Varadhan and Roland,
// "Simple and globally convergent methods for accelerating the convergence of
// any EM algorithm", Scand. J. Statistics 35, 2008).
//
// EM crawls where components overlap: each step gains less than the last, by a
// nearly constant ratio, for hundreds of steps. From θ0, θ1 = F(θ0) and
// θ2 = F(θ1) (F one E- and M-step), with r = θ1 - θ0 and v = θ2 - 2θ1 + θ0,
// the point θ0 - 2αr + α²v with α = -|r| / |v| jumps along that geometric
// sequence; α = -1 gives θ2 itself. em_fit.cpp keeps a jump only if its
// likelihood is at least θ1's, and halves the step towards -1 otherwise, so the
// likelihood never falls.
//
// The parameters are extrapolated as one unconstrained vector: per component,
// log w, μ, and the rows of the lower triangle of Σ's Cholesky factor with the
// diagonal as logs. Every point on the line is then a mixture: positive
// weights (renormalised) and positive-definite covariances.
#pragma once

#include <Eigen/Core>

#include "freespace/classifier/em_mstep.hpp"

namespace autochroma::freespace {

// Empty if a covariance is not positive definite.
Eigen::VectorXd toUnconstrained(const MixtureParameters& p);
MixtureParameters fromUnconstrained(const Eigen::VectorXd& v, Eigen::Index components,
                                    Eigen::Index dims);

struct Extrapolation {
  Eigen::VectorXd origin;  // θ0
  Eigen::VectorXd r;       // θ1 - θ0
  Eigen::VectorXd v;       // θ2 - 2θ1 + θ0
  double alpha = -1.0;     // SqS3's -|r| / |v|; -1 (plain EM) when the steps do not shrink
  Eigen::VectorXd at(double step) const { return origin - 2.0 * step * r + step * step * v; }
};
Extrapolation extrapolation(const Eigen::VectorXd& theta0, const Eigen::VectorXd& theta1,
                            const Eigen::VectorXd& theta2);

}  // namespace autochroma::freespace
