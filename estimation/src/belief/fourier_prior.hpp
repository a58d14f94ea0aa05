// Prior draws of the belief's GP from random Fourier features (Rahimi and Recht 2007), in
// sine-cosine pairs: f(x) = sqrt(s^2 / D) sum_j (a_j cos(w_j . x) + b_j sin(w_j . x)) with
// a_j, b_j ~ N(0, 1) and the frequencies w_j drawn from the kernel's spectral density in 3-D
// (Bochner): N(0, I / l^2) for the squared exponential, and for a Matern kernel of smoothness nu
// a multivariate Student t with 2 nu degrees of freedom and scale I / l^2 (w = z / l *
// sqrt(2 nu / g), z standard normal, g chi-squared with 2 nu degrees). The pairs need no random
// phase, which halves the variance of the kernel estimate against phase features of the same
// count. Restricted to the unit sphere this is the belief's kernel on the chordal distance.
//
// The features and the weights are single precision: a draw only has to be right to well
// within its own Monte-Carlo spread, and floats halve the cost of the feature products and let
// the trigonometry vectorize.
#pragma once

#include <Eigen/Core>
#include <random>

#include "tactex/estimation/belief/gp_kernel.hpp"

namespace tactex::estimation::detail {

class FourierPrior {
 public:
  // `features` = 2 D (even, >= 2); draws the D frequencies from rng.
  FourierPrior(int features, GpKernel kernel, double length_scale, double signal_variance,
               std::mt19937_64& rng);

  [[nodiscard]] int featureCount() const { return 2 * static_cast<int>(frequencies_.cols()); }

  // Standard-normal weights for `draws` joint prior draws, from rng.
  [[nodiscard]] Eigen::MatrixXf drawWeights(int draws, std::mt19937_64& rng) const;

  // out (points x draws) = the prior draws with `weights` at the columns of `points`; `out`
  // must already have that size (a block of a larger matrix is fine).
  void evaluate(const Eigen::Ref<const Eigen::Matrix3Xd>& points, const Eigen::MatrixXf& weights,
                Eigen::Ref<Eigen::MatrixXd> out) const;

 private:
  Eigen::Matrix3Xf frequencies_;  // columns w_j
  float amplitude_ = 0.0F;        // sqrt(s^2 / D)
};

}  // namespace tactex::estimation::detail
