// Dense Gaussian-process algebra of the shape belief: the kernel, the log marginal likelihood
// with its analytic gradient, and the explicit inverse from a Cholesky factor (needed only for
// the gradient's trace terms). Inputs are unit directions (3 x N) and radii (N).
#pragma once

#include <Eigen/Core>
#include <optional>

#include "tactex/estimation/belief/gp_hyperparameters.hpp"

namespace tactex::estimation {

// out(i, j) = s^2 exp(-(1 - a_i . b_j) / l^2), i.e. s^2 exp(-|a_i - b_j|^2 / (2 l^2)): the
// paper's kernel, gpCovariance(GpKernel::kSquaredExponential, ...).
void squaredExponentialCovariance(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b,
                                  double length_scale, double signal_variance,
                                  Eigen::Ref<Eigen::MatrixXd> out);

// Order of the gradient: d/d log l, d/d log s^2, d/d log noise, d/d mean.
using GpGradient = Eigen::Matrix<double, 4, 1>;

struct GpLikelihood {
  double value = 0.0;
  GpGradient gradient = GpGradient::Zero();
};

// Buffers reused between evaluations on the same data, so an optimizer's many evaluations do
// not allocate.
class GpLikelihoodWorkspace {
 public:
  GpLikelihoodWorkspace(const Eigen::Matrix3Xd& directions, const Eigen::VectorXd& radii,
                        GpKernel kernel = GpKernel::kSquaredExponential);
  [[nodiscard]] int size() const { return static_cast<int>(radii_.size()); }
  [[nodiscard]] GpKernel kernel() const { return kernel_; }
  [[nodiscard]] const Eigen::VectorXd& radii() const { return radii_; }

  // Log marginal likelihood at h; with_gradient adds the analytic gradient (three Cholesky
  // costs instead of one). Value and gradient at the point last evaluated are kept, so asking
  // for the other one there costs the missing part only. Returns false when the covariance is
  // not numerically positive definite.
  bool evaluate(const GpHyperparameters& h, bool with_gradient, GpLikelihood& out);

  // The likelihood maximized in closed form over the mean (generalized least squares) and the
  // common scale c of both variances (signal c, noise c * noise_ratio), within `bounds`, at
  // the given length scale and noise-to-signal ratio: one factorization, like evaluate().
  // `best` receives the maximizing hyperparameters; out.gradient(0) and out.gradient(2) are
  // the derivatives of the profiled likelihood by log length scale and log noise ratio (the
  // envelope theorem makes them the partial derivatives at `best`, plus the scale's own
  // derivative when the scale sits on a noise bound that moves with the ratio). A gradient
  // or value asked for again at the same point reuses what was computed there.
  bool evaluateProfiled(double length_scale, double noise_ratio,
                        const GpHyperparameterBounds& bounds, bool with_gradient, GpLikelihood& out,
                        GpHyperparameters& best);

  // The likelihood with a known noise variance, maximized in closed form over the mean (within
  // `bounds`) at the given length scale and signal variance: one factorization. `best`
  // receives the hyperparameters; out.gradient(0) and out.gradient(1) are the derivatives by
  // log length scale and log signal variance (partials at the profiled mean).
  bool evaluateKnownNoise(double length_scale, double signal_variance, double noise_variance,
                          const GpHyperparameterBounds& bounds, bool with_gradient,
                          GpLikelihood& out, GpHyperparameters& best);

 private:
  enum class FactorState { kNone, kFactor, kInverse };
  // Where the current factor was profiled: evaluateProfiled's arguments (`second` the noise
  // ratio), or evaluateKnownNoise's (`second` the signal variance, `noise` set).
  struct ProfiledPoint {
    double length_scale = 0.0;
    double second = 0.0;
    std::optional<double> noise;
    GpHyperparameterBounds bounds;
    bool on_noise_bound = false;
  };
  bool factorize(const GpHyperparameters& h);
  Eigen::ArrayXd::SegmentReturnType halfSquaredDistances(Eigen::Index j, Eigen::Index count);
  bool profile(double length_scale, double noise_ratio, const GpHyperparameterBounds& bounds);
  bool profileMean(double length_scale, double signal_variance, double noise_variance,
                   const GpHyperparameterBounds& bounds);
  // On a fresh factor: whitens the radii and the ones into alpha_ and residual_, and returns
  // the generalized-least-squares mean within the bounds, already taken off alpha_.
  double whitenedMean(const GpHyperparameterBounds& bounds);
  // With alpha_ whitened and the mean taken off: the log likelihood, alpha_ = K^-1 (r - mean)
  // and the residual; false when the value is not finite.
  bool finishProfile(double mean);
  [[nodiscard]] bool profiledAt(double length_scale, double second,
                                const std::optional<double>& noise,
                                const GpHyperparameterBounds& bounds) const;
  bool gradientAtFactor(const GpHyperparameters& h, GpLikelihood& out);
  bool addGradient(const GpHyperparameters& h, GpLikelihood& out);
  Eigen::VectorXd radii_;
  GpKernel kernel_;
  FactorState state_ = FactorState::kNone;
  GpHyperparameters factored_at_;
  std::optional<ProfiledPoint> profiled_;
  double value_ = 0.0;
  GpGradient gradient_ = GpGradient::Zero();  // at the factored point, once computed
  Eigen::MatrixX3d points_;                   // the unit directions as rows
  Eigen::ArrayXd half_distance_;              // scratch: 1 - u_i . u_j for one column
  Eigen::ArrayXd signal_;                     // scratch: dK/d log l of one column
  Eigen::MatrixXd factor_;  // lower: Cholesky factor of K, or K^-1 after a gradient
  Eigen::VectorXd alpha_;
  Eigen::VectorXd residual_;
};

// Overwrites the lower triangle of `factor_then_inverse` (a Cholesky factor L of K) with the
// lower triangle of K^-1 (LAPACK dpotri: about twice the flops of the factorization). The strict
// upper triangle is left untouched. Throws std::invalid_argument for a singular factor.
void invertFromCholeskyInPlace(Eigen::Ref<Eigen::MatrixXd> factor_then_inverse);

}  // namespace tactex::estimation
