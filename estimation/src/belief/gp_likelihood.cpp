#include "tactex/estimation/belief/gp_likelihood.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gp_lapack.hpp"
#include "kernel_values.hpp"

namespace tactex::estimation {
namespace {

constexpr double kLogTwoPi = 1.8378770664093454836;

bool sameBounds(const GpHyperparameterBounds& a, const GpHyperparameterBounds& b) {
  return a.min_length_scale == b.min_length_scale && a.max_length_scale == b.max_length_scale &&
         a.min_signal_variance == b.min_signal_variance &&
         a.max_signal_variance == b.max_signal_variance &&
         a.min_noise_variance == b.min_noise_variance &&
         a.max_noise_variance == b.max_noise_variance && a.min_mean == b.min_mean &&
         a.max_mean == b.max_mean;
}

}  // namespace

void squaredExponentialCovariance(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b,
                                  double length_scale, double signal_variance,
                                  Eigen::Ref<Eigen::MatrixXd> out) {
  gpCovariance(GpKernel::kSquaredExponential, a, b, length_scale, signal_variance, out);
}

void invertFromCholeskyInPlace(Eigen::Ref<Eigen::MatrixXd> factor_then_inverse) {
  if (factor_then_inverse.rows() != factor_then_inverse.cols()) {
    throw std::invalid_argument("invertFromCholeskyInPlace: the factor must be square");
  }
  if (!detail::inverseFromCholeskyLowerInPlace(factor_then_inverse)) {
    throw std::invalid_argument("invertFromCholeskyInPlace: the factor is singular");
  }
}

GpLikelihoodWorkspace::GpLikelihoodWorkspace(const Eigen::Matrix3Xd& directions,
                                             const Eigen::VectorXd& radii, GpKernel kernel)
    : radii_(radii), kernel_(kernel) {
  if (directions.cols() != radii.size()) {
    throw std::invalid_argument("GpLikelihoodWorkspace: directions and radii differ in count");
  }
  points_ = directions.transpose();
  half_distance_.resize(radii.size());
  signal_.resize(radii.size());
  factor_.resize(radii.size(), radii.size());
  alpha_.resize(radii.size());
  residual_.resize(radii.size());
}

Eigen::ArrayXd::SegmentReturnType GpLikelihoodWorkspace::halfSquaredDistances(Eigen::Index j,
                                                                              Eigen::Index count) {
  // 1 - u_i . u_j for the last `count` points i, from the point coordinates: three contiguous
  // multiply-adds per entry are cheaper than reading a stored N x N Gram matrix.
  const Eigen::Index first = points_.rows() - count;
  auto out = half_distance_.head(count);
  out = 1.0 - (points_.col(0).segment(first, count).array() * points_(j, 0) +
               points_.col(1).segment(first, count).array() * points_(j, 1) +
               points_.col(2).segment(first, count).array() * points_(j, 2));
  return out;
}

bool GpLikelihoodWorkspace::factorize(const GpHyperparameters& h) {
  const Eigen::Index n = radii_.size();
  // Only the lower triangle: the Cholesky reads nothing else.
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto distance = halfSquaredDistances(j, n - j);
    detail::kernelValues(kernel_, distance.data(), factor_.col(j).tail(n - j).data(), n - j,
                         h.length_scale, h.signal_variance);
  }
  factor_.diagonal().array() += h.noise_variance;
  return detail::choleskyLowerInPlace(factor_);
}

bool GpLikelihoodWorkspace::evaluate(const GpHyperparameters& h, bool with_gradient,
                                     GpLikelihood& out) {
  const Eigen::Index n = radii_.size();
  // An optimizer asks for the value and then the gradient at the same point: keep the factor.
  const bool same_point =
      state_ != FactorState::kNone && h.length_scale == factored_at_.length_scale &&
      h.signal_variance == factored_at_.signal_variance &&
      h.noise_variance == factored_at_.noise_variance && h.mean == factored_at_.mean;
  if (!same_point) {
    state_ = FactorState::kNone;
    profiled_.reset();
    if (!factorize(h)) return false;
    const auto lower = factor_.triangularView<Eigen::Lower>();
    residual_ = radii_.array() - h.mean;
    alpha_ = lower.solve(residual_);
    const double quadratic = alpha_.squaredNorm();
    factor_.transpose().triangularView<Eigen::Upper>().solveInPlace(alpha_);
    const double log_determinant = 2.0 * factor_.diagonal().array().log().sum();
    value_ = -0.5 * quadratic - 0.5 * log_determinant - 0.5 * static_cast<double>(n) * kLogTwoPi;
    if (!std::isfinite(value_)) return false;
    state_ = FactorState::kFactor;
    factored_at_ = h;
  }
  out.value = value_;
  if (!with_gradient) return true;
  return gradientAtFactor(h, out);
}

bool GpLikelihoodWorkspace::profiledAt(double length_scale, double second,
                                       const std::optional<double>& noise,
                                       const GpHyperparameterBounds& bounds) const {
  return state_ != FactorState::kNone && profiled_ && profiled_->length_scale == length_scale &&
         profiled_->second == second && profiled_->noise == noise &&
         sameBounds(profiled_->bounds, bounds);
}

bool GpLikelihoodWorkspace::evaluateProfiled(double length_scale, double noise_ratio,
                                             const GpHyperparameterBounds& bounds,
                                             bool with_gradient, GpLikelihood& out,
                                             GpHyperparameters& best) {
  // An optimizer asks for the value and then the gradient at the same point: keep the factor.
  if (!profiledAt(length_scale, noise_ratio, std::nullopt, bounds) &&
      !profile(length_scale, noise_ratio, bounds)) {
    return false;
  }
  best = factored_at_;
  out.value = value_;
  if (!with_gradient) return true;
  const bool on_noise_bound = profiled_->on_noise_bound;
  if (!gradientAtFactor(best, out)) return false;
  if (on_noise_bound) out.gradient(2) -= out.gradient(1) + out.gradient(2);
  return true;
}

bool GpLikelihoodWorkspace::evaluateKnownNoise(double length_scale, double signal_variance,
                                               double noise_variance,
                                               const GpHyperparameterBounds& bounds,
                                               bool with_gradient, GpLikelihood& out,
                                               GpHyperparameters& best) {
  if (!profiledAt(length_scale, signal_variance, noise_variance, bounds) &&
      !profileMean(length_scale, signal_variance, noise_variance, bounds)) {
    return false;
  }
  best = factored_at_;
  out.value = value_;
  if (!with_gradient) return true;
  return gradientAtFactor(best, out);
}

bool GpLikelihoodWorkspace::profileMean(double length_scale, double signal_variance,
                                        double noise_variance,
                                        const GpHyperparameterBounds& bounds) {
  state_ = FactorState::kNone;
  profiled_.reset();
  if (!factorize({length_scale, signal_variance, noise_variance, 0.0})) return false;
  const double mean = whitenedMean(bounds);
  if (!finishProfile(mean)) return false;
  factored_at_ = {length_scale, signal_variance, noise_variance, mean};
  profiled_ = ProfiledPoint{length_scale, signal_variance, noise_variance, bounds, false};
  return true;
}

double GpLikelihoodWorkspace::whitenedMean(const GpHyperparameterBounds& bounds) {
  const auto lower = factor_.triangularView<Eigen::Lower>();
  alpha_ = lower.solve(radii_);
  residual_ = lower.solve(Eigen::VectorXd::Ones(radii_.size()));
  const double mean =
      std::clamp(residual_.dot(alpha_) / residual_.squaredNorm(), bounds.min_mean, bounds.max_mean);
  alpha_ -= mean * residual_;
  return mean;
}

bool GpLikelihoodWorkspace::finishProfile(double mean) {
  const double log_determinant = 2.0 * factor_.diagonal().array().log().sum();
  value_ = -0.5 * alpha_.squaredNorm() - 0.5 * log_determinant -
           0.5 * static_cast<double>(radii_.size()) * kLogTwoPi;
  factor_.transpose().triangularView<Eigen::Upper>().solveInPlace(alpha_);
  residual_ = radii_.array() - mean;
  if (!std::isfinite(value_)) return false;
  state_ = FactorState::kFactor;
  return true;
}

bool GpLikelihoodWorkspace::profile(double length_scale, double noise_ratio,
                                    const GpHyperparameterBounds& bounds) {
  const Eigen::Index n = radii_.size();
  state_ = FactorState::kNone;
  profiled_.reset();
  if (!factorize({length_scale, 1.0, noise_ratio, 0.0})) return false;
  // The mean and the scale follow from inner products of the whitened radii and ones.
  const double mean = whitenedMean(bounds);
  const double low = std::max(bounds.min_signal_variance, bounds.min_noise_variance / noise_ratio);
  const double high = std::min(bounds.max_signal_variance, bounds.max_noise_variance / noise_ratio);
  const double unclamped = alpha_.squaredNorm() / static_cast<double>(n);
  const double scale = std::clamp(unclamped, low, high);
  const bool on_noise_bound = (scale == low && low > bounds.min_signal_variance) ||
                              (scale == high && high < bounds.max_signal_variance);
  const double root = std::sqrt(scale);
  factor_.triangularView<Eigen::Lower>() *= root;
  alpha_ /= root;
  if (!finishProfile(mean)) return false;
  factored_at_ = {length_scale, scale, scale * noise_ratio, mean};
  profiled_ = ProfiledPoint{length_scale, noise_ratio, std::nullopt, bounds, on_noise_bound};
  return true;
}

bool GpLikelihoodWorkspace::gradientAtFactor(const GpHyperparameters& h, GpLikelihood& out) {
  // Ipopt may ask for the value after the gradient at the same point (it does at its start):
  // the inverse has replaced the factor by then, but value and gradient are kept.
  if (state_ == FactorState::kInverse) {
    out.gradient = gradient_;
    return true;
  }
  if (!addGradient(h, out)) {
    state_ = FactorState::kNone;  // the factor is gone and no gradient is kept
    return false;
  }
  gradient_ = out.gradient;
  return true;
}

bool GpLikelihoodWorkspace::addGradient(const GpHyperparameters& h, GpLikelihood& out) {
  const Eigen::Index n = radii_.size();
  state_ = FactorState::kInverse;
  if (!detail::inverseFromCholeskyLowerInPlace(factor_)) return false;
  // sum over i > j of (alpha_i alpha_j - Kinv_ij) dk_ij / d log l; the diagonal adds 0.
  double length_sum = 0.0;
  for (Eigen::Index j = 0; j + 1 < n; ++j) {
    const Eigen::Index m = n - j - 1;
    const auto one_minus_gram = halfSquaredDistances(j, m);
    auto derivative = signal_.head(m);
    detail::kernelLengthDerivatives(kernel_, one_minus_gram.data(), derivative.data(), m,
                                    h.length_scale, h.signal_variance);
    const auto outer = alpha_(j) * alpha_.tail(m).array() - factor_.col(j).tail(m).array();
    length_sum += (outer * derivative).sum();
  }
  const double trace = factor_.diagonal().sum();
  const double alpha_squared = alpha_.squaredNorm();
  const double alpha_residual = alpha_.dot(residual_);
  out.gradient(0) = length_sum;
  out.gradient(1) = 0.5 * ((alpha_residual - h.noise_variance * alpha_squared) -
                           (static_cast<double>(n) - h.noise_variance * trace));
  out.gradient(2) = 0.5 * h.noise_variance * (alpha_squared - trace);
  out.gradient(3) = alpha_.sum();
  return out.gradient.allFinite();
}

}  // namespace tactex::estimation
