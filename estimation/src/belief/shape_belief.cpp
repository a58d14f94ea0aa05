#include "tactex/estimation/belief/shape_belief.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "../options_check.hpp"
#include "gp_lapack.hpp"
#include "tactex/estimation/belief/gp_likelihood.hpp"

namespace tactex::estimation {
namespace {

constexpr double kLogTwoPi = 1.8378770664093454836;
constexpr Eigen::Index kPredictBatch = 1024;

void requireFinite(const Eigen::Matrix3Xd& points, const char* what) {
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    if (!points.col(i).allFinite()) {
      std::ostringstream message;
      message << what << ": point " << i << " is not finite (" << points.col(i).transpose()
              << "); expected finite coordinates in metres";
      throw std::invalid_argument(message.str());
    }
  }
}

// A cloud the belief can be fitted to: enough points, finite, spanning more than a line.
void requireCloud(const Eigen::Matrix3Xd& points, const char* what) {
  if (points.cols() == 0) throw std::invalid_argument(std::string(what) + ": empty point cloud");
  requireFinite(points, what);
  if (points.cols() < 4) {
    std::ostringstream message;
    message << what << ": " << points.cols()
            << " points, need at least 4 (one per GP hyperparameter)";
    throw std::invalid_argument(message.str());
  }
  const Eigen::Vector3d centroid = points.rowwise().mean();
  const Eigen::Matrix3Xd centred = points.colwise() - centroid;
  const Eigen::Matrix3d scatter = centred * centred.transpose();
  const Eigen::Vector3d spread =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter, Eigen::EigenvaluesOnly).eigenvalues();
  // Eigenvalues ascending: a line has one non-zero spread, a point none.
  if (!(spread(1) > 1e-12 * spread(2)) || spread(2) <= 0.0) {
    std::ostringstream message;
    message << what << ": the " << points.cols()
            << " points are collinear or coincident (scatter eigenvalues " << spread.transpose()
            << " m^2); a surface needs points spanning a plane";
    throw std::invalid_argument(message.str());
  }
}

// Directions and radii of points seen from `centre`; rejects a point at the centre.
void toRays(const Eigen::Matrix3Xd& points, const Eigen::Vector3d& centre, const char* what,
            Eigen::Matrix3Xd& directions, Eigen::VectorXd& radii) {
  directions = points.colwise() - centre;
  radii = directions.colwise().norm().transpose();
  const double scale = std::max(radii.maxCoeff(), 1e-300);
  for (Eigen::Index i = 0; i < radii.size(); ++i) {
    if (!(radii(i) > 1e-9 * scale)) {
      std::ostringstream message;
      message << what << ": point " << i << " lies at the belief centre (" << centre.transpose()
              << "); its direction is undefined";
      throw std::invalid_argument(message.str());
    }
    directions.col(i) /= radii(i);
  }
}

Eigen::Matrix3Xd normalizedQueries(const Eigen::Matrix3Xd& directions) {
  Eigen::Matrix3Xd unit = directions;
  for (Eigen::Index i = 0; i < unit.cols(); ++i) {
    const double length = unit.col(i).norm();
    if (!std::isfinite(length) || length <= 0.0) {
      std::ostringstream message;
      message << "ShapeBelief::predict: direction " << i << " (" << unit.col(i).transpose()
              << ") is not a finite non-zero vector";
      throw std::invalid_argument(message.str());
    }
    unit.col(i) /= length;
  }
  return unit;
}

// Capacity of a factor buffer holding n points: half as much again, as a growing vector does.
Eigen::Index grownCapacity(Eigen::Index n) {
  return n + n / 2;
}

// Lower Cholesky factor of K for the given rays, in a square buffer of `capacity` columns.
Eigen::MatrixXd factorCovariance(GpKernel kernel, const Eigen::Matrix3Xd& directions,
                                 const GpHyperparameters& h, Eigen::Index capacity) {
  const Eigen::Index n = directions.cols();
  Eigen::MatrixXd buffer(capacity, capacity);
  auto block = buffer.topLeftCorner(n, n);
  gpCovariance(kernel, directions, directions, h.length_scale, h.signal_variance, block);
  block.diagonal().array() += h.noise_variance;
  if (!detail::choleskyLowerInPlace(block)) {
    throw std::invalid_argument(
        "ShapeBelief: covariance is not positive definite at length scale " +
        std::to_string(h.length_scale) + ", noise variance " + std::to_string(h.noise_variance));
  }
  return buffer;
}

double logLikelihoodFromFactor(const Eigen::Ref<const Eigen::MatrixXd>& factor,
                               const Eigen::VectorXd& whitened_residual) {
  const double n = static_cast<double>(whitened_residual.size());
  return -0.5 * whitened_residual.squaredNorm() - factor.diagonal().array().log().sum() -
         0.5 * n * kLogTwoPi;
}

}  // namespace

const robot::ParameterList<ShapeBeliefOptions>& ShapeBeliefOptions::parameters() {
  using robot::ValueRange;
  static const robot::ParameterList<ShapeBeliefOptions> list = [] {
    robot::ParameterList<ShapeBeliefOptions> built("ShapeBeliefOptions");
    built
        .boolean("profile_mean_and_scale_on_update",
                 &ShapeBeliefOptions::profile_mean_and_scale_on_update,
                 "re-fit the mean and the variance scale in closed form after added points")
        .integer("exact_sample_limit", &ShapeBeliefOptions::exact_sample_limit, "",
                 ValueRange::atLeast(0),
                 "largest grid sampled exactly (Cholesky); larger grids are sampled pathwise")
        .integer("fourier_features", &ShapeBeliefOptions::fourier_features, "",
                 ValueRange::atLeast(2), "random Fourier features of pathwise samples, even")
        .real("sample_jitter", &ShapeBeliefOptions::sample_jitter, "", ValueRange::nonNegative(),
              "diagonal jitter before sampling, relative to the signal variance")
        .choice("kernel", &ShapeBeliefOptions::kernel, gpKernelNames(),
                "covariance family of the radius over directions (squared_exponential: the "
                "paper's)")
        .choice("noise", &ShapeBeliefOptions::noise, {"fitted", "known"},
                "observation noise: a fitted hyperparameter, or known_noise_sd with the floor")
        .real("known_noise_sd", &ShapeBeliefOptions::known_noise_sd, "m", ValueRange::nonNegative(),
              "the sensing's noise on a point, when noise is known")
        .real("noise_floor_sd", &ShapeBeliefOptions::noise_floor_sd, "m", ValueRange::nonNegative(),
              "jitter added in quadrature to a known noise")
        .real("min_signal_sd", &ShapeBeliefOptions::min_signal_sd, "m", ValueRange::nonNegative(),
              "smallest prior spread of the radius the fit may choose (0: no floor)")
        .real("max_length_scale", &ShapeBeliefOptions::max_length_scale, "",
              ValueRange::closed(0.05, 4.0),
              "largest kernel length scale the fit may choose, chordal (4: no ceiling)");
    return built;
  }();
  return list;
}

GpModel ShapeBeliefOptions::model() const {
  GpModel model;
  model.kernel = parseGpKernel(kernel);
  if (noise == "known") {
    model.known_noise_variance = known_noise_sd * known_noise_sd + noise_floor_sd * noise_floor_sd;
  }
  return model;
}

void ShapeBeliefOptions::validate() const {
  parameters().validate(*this);
  if (noise == "known" && !(known_noise_sd > 0.0 || noise_floor_sd > 0.0)) {
    throw robot::InvalidParameter(
        "ShapeBeliefOptions.noise = known with known_noise_sd = 0 m and noise_floor_sd = 0 m, "
        "expected a positive noise or floor (a noise-free GP does not factor)");
  }
  if (fourier_features % 2 != 0) {
    throw robot::InvalidParameter(
        "ShapeBeliefOptions.fourier_features = " + std::to_string(fourier_features) +
        ", expected an even count (sine-cosine pairs)");
  }
  if (centre && !centre->allFinite()) {
    std::ostringstream message;
    message << "ShapeBeliefOptions.centre = (" << centre->transpose()
            << ") m, expected finite coordinates";
    throw robot::InvalidParameter(message.str());
  }
  fit.validate();
}

ShapeBelief::ShapeBelief(ShapeBeliefOptions options) : options_(std::move(options)) {
  detail::requireValidOptions("ShapeBelief", options_.fit);
  detail::requireValidOptions("ShapeBelief", options_);
  model_ = options_.model();
}

void ShapeBelief::requireFitted(const char* what) const {
  if (empty()) throw std::logic_error(std::string(what) + ": the belief has no points yet");
}

void ShapeBelief::adopt(const Eigen::Vector3d& centre, Eigen::Matrix3Xd directions,
                        Eigen::VectorXd radii, const GpHyperparameters& hyper,
                        const GpHyperparameterBounds& bounds) {
  // Everything that can throw happens on locals; the members change only at the end.
  const Eigen::Index n = radii.size();
  // Room for later addPoints calls, so that they write into place instead of copying the
  // factor (untouched pages of the spare room cost nothing until an update writes them).
  Eigen::MatrixXd factor = factorCovariance(model_.kernel, directions, hyper, grownCapacity(n));
  const auto block = factor.topLeftCorner(n, n);
  Eigen::VectorXd whitened =
      block.triangularView<Eigen::Lower>().solve((radii.array() - hyper.mean).matrix());
  const double log_likelihood = logLikelihoodFromFactor(block, whitened);
  Eigen::VectorXd alpha = block.transpose().triangularView<Eigen::Upper>().solve(whitened);
  centre_ = centre;
  directions_.swap(directions);
  radii_.swap(radii);
  factor_.swap(factor);
  alpha_.swap(alpha);
  hyper_ = hyper;
  bounds_ = bounds;
  log_likelihood_ = log_likelihood;
  count_ = n;
}

GpHyperparameterBounds ShapeBelief::fitBounds(const Eigen::VectorXd& radii) const {
  GpHyperparameterBounds bounds = GpHyperparameterBounds::forRadii(radii);
  if (model_.known_noise_variance) {
    bounds.min_noise_variance = bounds.max_noise_variance = *model_.known_noise_variance;
  }
  const double signal_floor = options_.min_signal_sd * options_.min_signal_sd;
  bounds.min_signal_variance =
      std::min(std::max(bounds.min_signal_variance, signal_floor), bounds.max_signal_variance);
  bounds.max_length_scale = std::max(std::min(bounds.max_length_scale, options_.max_length_scale),
                                     bounds.min_length_scale);
  return bounds;
}

void ShapeBelief::fit(const Eigen::Matrix3Xd& points, std::mt19937_64& rng) {
  requireCloud(points, "ShapeBelief::fit");
  const Eigen::Vector3d centre =
      options_.centre ? *options_.centre : Eigen::Vector3d(points.rowwise().mean());
  Eigen::Matrix3Xd directions;
  Eigen::VectorXd radii;
  toRays(points, centre, "ShapeBelief::fit", directions, radii);
  const GpHyperparameterBounds bounds = fitBounds(radii);
  std::optional<GpHyperparameters> warm;
  if (!empty()) warm = bounds.clamp(hyper_);
  const GpFitResult fitted =
      fitGpHyperparameters(directions, radii, bounds, warm, options_.fit, rng, model_);
  adopt(centre, std::move(directions), std::move(radii), fitted.hyperparameters, bounds);
}

void ShapeBelief::fit(const Eigen::Matrix3Xd& points, const GpHyperparameters& fixed) {
  requireCloud(points, "ShapeBelief::fit");
  const Eigen::Vector3d centre =
      options_.centre ? *options_.centre : Eigen::Vector3d(points.rowwise().mean());
  Eigen::Matrix3Xd directions;
  Eigen::VectorXd radii;
  toRays(points, centre, "ShapeBelief::fit", directions, radii);
  if (!(fixed.length_scale > 0.0 && fixed.signal_variance > 0.0 && fixed.noise_variance > 0.0) ||
      !std::isfinite(fixed.mean)) {
    throw std::invalid_argument(
        "ShapeBelief::fit: fixed hyperparameters need positive length scale and variances");
  }
  const auto bounds = GpHyperparameterBounds::forRadii(radii);
  adopt(centre, std::move(directions), std::move(radii), fixed, bounds);
}

void ShapeBelief::refitHyperparameters(std::mt19937_64& rng) {
  requireFitted("ShapeBelief::refitHyperparameters");
  GpFitOptions warm_options = options_.fit;
  warm_options.restarts = 0;
  const GpFitResult fitted =
      fitGpHyperparameters(directions(), radii(), bounds_, hyper_, warm_options, rng, model_);
  adopt(centre_, directions(), radii(), fitted.hyperparameters, bounds_);
}

BeliefUpdateReport ShapeBelief::addPoints(const Eigen::Matrix3Xd& points) {
  if (empty()) {
    std::mt19937_64 unused(0);  // no restarts: the default start draws nothing
    ShapeBelief fresh(options_);
    fresh.options_.fit.restarts = 0;
    fresh.fit(points, unused);
    fresh.options_ = options_;
    *this = std::move(fresh);
    return {pointCount(), pointCount(), log_likelihood_};
  }
  if (points.cols() == 0) {
    throw std::invalid_argument("ShapeBelief::addPoints: empty point cloud");
  }
  requireFinite(points, "ShapeBelief::addPoints");
  Eigen::Matrix3Xd new_directions;
  Eigen::VectorXd new_radii;
  toRays(points, centre_, "ShapeBelief::addPoints", new_directions, new_radii);
  const Eigen::Index n = count_;
  const Eigen::Index k = new_radii.size();
  const Eigen::Index total = n + k;

  // Block extension: L21 = K21 L11^-T, L22 = chol(K22 - L21 L21^T).
  Eigen::MatrixXd cross(n, k);
  gpCovariance(model_.kernel, directions_, new_directions, hyper_.length_scale,
               hyper_.signal_variance, cross);
  detail::solveLowerInPlace(factor_.topLeftCorner(n, n), cross);
  Eigen::MatrixXd corner(k, k);
  gpCovariance(model_.kernel, new_directions, new_directions, hyper_.length_scale,
               hyper_.signal_variance, corner);
  corner.diagonal().array() += hyper_.noise_variance;
  detail::subtractGramLower(cross, corner);
  if (!detail::choleskyLowerInPlace(corner)) {
    throw std::invalid_argument(
        "ShapeBelief::addPoints: extended covariance is not positive definite (duplicate points "
        "with a tiny noise variance?)");
  }

  // Write the new blocks into spare capacity (or a larger copy); the valid top-left block is not
  // touched, so the belief is unchanged if anything below throws.
  Eigen::MatrixXd grown;
  const bool grow = factor_.rows() < total;
  if (grow) {
    const Eigen::Index capacity = std::max(total, grownCapacity(n));
    grown.resize(capacity, capacity);
    grown.topLeftCorner(n, n).triangularView<Eigen::Lower>() =
        factor_.topLeftCorner(n, n).triangularView<Eigen::Lower>();
  }
  Eigen::MatrixXd& target = grow ? grown : factor_;
  target.block(n, 0, k, n) = cross.transpose();
  target.block(n, n, k, k).triangularView<Eigen::Lower>() = corner.triangularView<Eigen::Lower>();

  Eigen::Matrix3Xd directions(3, total);
  directions << directions_, new_directions;
  Eigen::VectorXd radii(total);
  radii << radii_, new_radii;
  const auto lower = target.topLeftCorner(total, total).triangularView<Eigen::Lower>();

  GpHyperparameters hyper = hyper_;
  double scale = 1.0;
  Eigen::VectorXd whitened;
  if (!options_.profile_mean_and_scale_on_update) {
    whitened = lower.solve((radii.array() - hyper.mean).matrix());
  } else {
    // Generalized-least-squares mean, then the variance scale s that maximizes the likelihood
    // of K' = s K: s = r^T K^-1 r / N. Both keep the factor up to a scalar.
    // One pass over the factor for both right-hand sides.
    Eigen::MatrixXd whitened_pair(total, 2);
    whitened_pair << radii, Eigen::VectorXd::Ones(total);
    detail::solveLowerInPlace(target.topLeftCorner(total, total), whitened_pair);
    const auto whitened_radii = whitened_pair.col(0);
    const auto whitened_ones = whitened_pair.col(1);
    hyper.mean = std::clamp(whitened_ones.dot(whitened_radii) / whitened_ones.squaredNorm(),
                            bounds_.min_mean, bounds_.max_mean);
    whitened = whitened_radii - hyper.mean * whitened_ones;
    // A known noise fixes the scale: only the mean moves.
    if (!model_.known_noise_variance) {
      scale = whitened.squaredNorm() / static_cast<double>(total);
      scale = std::clamp(scale, bounds_.min_signal_variance / hyper.signal_variance,
                         bounds_.max_signal_variance / hyper.signal_variance);
      scale = std::clamp(scale, bounds_.min_noise_variance / hyper.noise_variance,
                         bounds_.max_noise_variance / hyper.noise_variance);
      hyper.signal_variance *= scale;
      hyper.noise_variance *= scale;
    }
  }
  const double root = std::sqrt(scale);
  whitened /= root;
  const double log_determinant_factor =
      lower.nestedExpression().diagonal().head(total).array().log().sum() +
      static_cast<double>(total) * std::log(root);
  const double log_likelihood = -0.5 * whitened.squaredNorm() - log_determinant_factor -
                                0.5 * static_cast<double>(total) * kLogTwoPi;
  Eigen::VectorXd alpha = lower.transpose().solve(whitened) / root;

  // Commit: no-throw from here on.
  if (grow) factor_.swap(grown);
  if (scale != 1.0) factor_.topLeftCorner(total, total).triangularView<Eigen::Lower>() *= root;
  directions_.swap(directions);
  radii_.swap(radii);
  alpha_.swap(alpha);
  hyper_ = hyper;
  log_likelihood_ = log_likelihood;
  count_ = total;
  return {static_cast<int>(k), static_cast<int>(total), log_likelihood};
}

Eigen::MatrixXd ShapeBelief::crossCovariance(const Eigen::Matrix3Xd& queries) const {
  Eigen::MatrixXd cross(count_, queries.cols());
  gpCovariance(model_.kernel, directions_, queries, hyper_.length_scale, hyper_.signal_variance,
               cross);
  return cross;
}

void ShapeBelief::predict(const Eigen::Matrix3Xd& directions, Eigen::VectorXd& mean,
                          Eigen::VectorXd& variance) const {
  requireFitted("ShapeBelief::predict");
  const Eigen::Matrix3Xd unit = normalizedQueries(directions);
  const Eigen::Index m = unit.cols();
  mean.resize(m);
  variance.resize(m);
  const auto lower = factor_.topLeftCorner(count_, count_);
  Eigen::MatrixXd cross;
  for (Eigen::Index start = 0; start < m; start += kPredictBatch) {
    const Eigen::Index width = std::min(kPredictBatch, m - start);
    cross = crossCovariance(unit.middleCols(start, width));
    mean.segment(start, width) = (cross.transpose() * alpha_).array() + hyper_.mean;
    detail::solveLowerInPlace(lower, cross);
    variance.segment(start, width) =
        (hyper_.signal_variance - cross.colwise().squaredNorm().array()).max(0.0).transpose();
  }
}

geometry::TriangleMesh ShapeBelief::meanMesh(const DirectionGrid& grid) const {
  return surfaceMesh(grid, 0.0);
}

geometry::TriangleMesh ShapeBelief::surfaceMesh(const DirectionGrid& grid,
                                                double std_multiple) const {
  if (!std::isfinite(std_multiple)) {
    throw std::invalid_argument("ShapeBelief::surfaceMesh: std_multiple must be finite, got " +
                                std::to_string(std_multiple));
  }
  Eigen::VectorXd mean, variance;
  predict(grid.directions(), mean, variance);
  const Eigen::VectorXd radius =
      (mean + std_multiple * variance.cwiseMax(0.0).cwiseSqrt()).cwiseMax(0.0);
  geometry::TriangleMesh mesh;
  mesh.vertices = (grid.directions().array().rowwise() * radius.transpose().array()).matrix();
  mesh.vertices.colwise() += centre_;
  mesh.faces = grid.triangles();
  return mesh;
}

}  // namespace tactex::estimation
