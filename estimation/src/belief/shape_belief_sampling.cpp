// Joint posterior samples of the shape belief on a direction grid.
#include <Eigen/Cholesky>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "fourier_prior.hpp"
#include "gp_lapack.hpp"
#include "tactex/estimation/belief/gp_likelihood.hpp"
#include "tactex/estimation/belief/shape_belief.hpp"

namespace tactex::estimation {
namespace {

constexpr Eigen::Index kGridBatch = 1024;

void requireSampleRequest(const std::shared_ptr<const DirectionGrid>& grid, int count,
                          const char* what) {
  if (!grid || grid->size() == 0) {
    throw std::invalid_argument(std::string(what) + ": need a non-empty direction grid");
  }
  if (count < 1) {
    std::ostringstream message;
    message << what << ": sample count " << count << ", expected at least 1";
    throw std::invalid_argument(message.str());
  }
}

Eigen::MatrixXd standardNormal(Eigen::Index rows, Eigen::Index cols, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd z(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j) {
    for (Eigen::Index i = 0; i < rows; ++i)
      z(i, j) = normal(rng);
  }
  return z;
}

}  // namespace

SurfaceSamples ShapeBelief::sample(std::shared_ptr<const DirectionGrid> grid, int count,
                                   std::mt19937_64& rng) const {
  requireSampleRequest(grid, count, "ShapeBelief::sample");
  if (grid->size() <= options_.exact_sample_limit) return sampleExact(std::move(grid), count, rng);
  return samplePathwise(std::move(grid), count, rng);
}

SurfaceSamples ShapeBelief::sampleExact(std::shared_ptr<const DirectionGrid> grid, int count,
                                        std::mt19937_64& rng) const {
  requireFitted("ShapeBelief::sampleExact");
  requireSampleRequest(grid, count, "ShapeBelief::sampleExact");
  const Eigen::Matrix3Xd& queries = grid->directions();
  const Eigen::Index g = queries.cols();
  Eigen::MatrixXd cross = crossCovariance(queries);
  const Eigen::VectorXd mean = (cross.transpose() * alpha_).array() + hyper_.mean;
  factor_.topLeftCorner(count_, count_).triangularView<Eigen::Lower>().solveInPlace(cross);
  Eigen::MatrixXd covariance(g, g);
  gpCovariance(model_.kernel, queries, queries, hyper_.length_scale, hyper_.signal_variance,
               covariance);
  covariance.selfadjointView<Eigen::Lower>().rankUpdate(cross.transpose(), -1.0);
  // The posterior covariance of nearby directions is nearly singular: add the smallest jitter
  // that makes it factor.
  double jitter = options_.sample_jitter * hyper_.signal_variance;
  for (int attempt = 0; attempt < 8; ++attempt, jitter *= 10.0) {
    Eigen::MatrixXd factor = covariance;
    factor.diagonal().array() += jitter;
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>, Eigen::Lower> llt(factor);
    if (llt.info() != Eigen::Success) continue;
    SurfaceSamples samples;
    samples.grid = std::move(grid);
    samples.radius = factor.triangularView<Eigen::Lower>() * standardNormal(g, count, rng);
    samples.radius.colwise() += mean;
    return samples;
  }
  throw std::runtime_error("ShapeBelief::sampleExact: posterior covariance does not factor");
}

SurfaceSamples ShapeBelief::samplePathwise(std::shared_ptr<const DirectionGrid> grid, int count,
                                           std::mt19937_64& rng) const {
  requireFitted("ShapeBelief::samplePathwise");
  requireSampleRequest(grid, count, "ShapeBelief::samplePathwise");
  const detail::FourierPrior prior(options_.fourier_features, model_.kernel, hyper_.length_scale,
                                   hyper_.signal_variance, rng);
  const Eigen::MatrixXf weights = prior.drawWeights(count, rng);
  // Posterior draw = prior draw + K(., X) K^-1 (r - mean - prior(X) - noise).
  Eigen::MatrixXd correction(count_, count);
  prior.evaluate(directions_.leftCols(count_), weights, correction);
  correction = -correction;
  correction -= std::sqrt(hyper_.noise_variance) * standardNormal(count_, count, rng);
  correction.colwise() += radii_.head(count_) - Eigen::VectorXd::Constant(count_, hyper_.mean);
  const auto factor = factor_.topLeftCorner(count_, count_);
  detail::solveLowerInPlace(factor, correction);
  detail::solveLowerTransposedInPlace(factor, correction);

  const Eigen::Matrix3Xd& queries = grid->directions();
  const Eigen::Index g = queries.cols();
  SurfaceSamples samples;
  samples.radius.resize(g, count);
  for (Eigen::Index start = 0; start < g; start += kGridBatch) {
    const Eigen::Index width = std::min(kGridBatch, g - start);
    const Eigen::Matrix3Xd batch = queries.middleCols(start, width);
    auto block = samples.radius.middleRows(start, width);
    prior.evaluate(batch, weights, block);
    detail::addTransposedProduct(crossCovariance(batch), correction, block);
  }
  samples.radius.array() += hyper_.mean;
  samples.grid = std::move(grid);
  return samples;
}

}  // namespace tactex::estimation
