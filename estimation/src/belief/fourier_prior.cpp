#include "fourier_prior.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "gp_lapack.hpp"

namespace tactex::estimation::detail {
namespace {

// Points per feature block: the block's features (points x 2 D floats) stay in cache while
// they are multiplied with the weights.
constexpr Eigen::Index kPointBlock = 64;

}  // namespace

FourierPrior::FourierPrior(int features, GpKernel kernel, double length_scale,
                           double signal_variance, std::mt19937_64& rng) {
  if (features < 2 || features % 2 != 0) {
    throw std::invalid_argument("FourierPrior: " + std::to_string(features) +
                                " features, expected an even count >= 2 (sine-cosine pairs)");
  }
  const int pairs = features / 2;
  // Degrees of freedom 2 nu of the Student t; 0 for the squared exponential's normal.
  const double freedom = kernel == GpKernel::kMatern52   ? 5.0
                         : kernel == GpKernel::kMatern32 ? 3.0
                                                         : 0.0;
  std::normal_distribution<double> normal;
  std::chi_squared_distribution<double> chi_squared(freedom > 0.0 ? freedom : 1.0);
  frequencies_.resize(3, pairs);
  for (int j = 0; j < pairs; ++j) {
    const double spread =
        (freedom > 0.0 ? std::sqrt(freedom / chi_squared(rng)) : 1.0) / length_scale;
    for (int k = 0; k < 3; ++k)
      frequencies_(k, j) = static_cast<float>(normal(rng) * spread);
  }
  amplitude_ = static_cast<float>(std::sqrt(signal_variance / pairs));
}

Eigen::MatrixXf FourierPrior::drawWeights(int draws, std::mt19937_64& rng) const {
  std::normal_distribution<float> normal;
  Eigen::MatrixXf weights(featureCount(), draws);
  for (Eigen::Index j = 0; j < weights.cols(); ++j) {
    for (Eigen::Index i = 0; i < weights.rows(); ++i)
      weights(i, j) = normal(rng);
  }
  return weights;
}

void FourierPrior::evaluate(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
                            const Eigen::MatrixXf& weights, Eigen::Ref<Eigen::MatrixXd> out) const {
  const Eigen::Index pairs = frequencies_.cols();
  Eigen::MatrixXf arguments;
  Eigen::MatrixXf features;
  Eigen::MatrixXf block_draws;
  for (Eigen::Index start = 0; start < points.cols(); start += kPointBlock) {
    const Eigen::Index rows = std::min(kPointBlock, points.cols() - start);
    arguments.noalias() = points.middleCols(start, rows).cast<float>().transpose() * frequencies_;
    features.resize(rows, 2 * pairs);
    features.leftCols(pairs) = arguments.array().cos();
    features.rightCols(pairs) = arguments.array().sin();
    block_draws.resize(rows, weights.cols());
    multiply(features, weights, block_draws);
    out.middleRows(start, rows) = (amplitude_ * block_draws).cast<double>();
  }
}

}  // namespace tactex::estimation::detail
