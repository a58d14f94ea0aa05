// The shape belief: a Gaussian process over the object's surface seen from an estimated centre,
// r = f(u) for unit directions u, with a kernel on the chordal distance chosen by name
// (gp_kernel.hpp; the paper's squared exponential stays selectable), a fitted constant mean and
// white noise, fitted or known (gp_hyperparameters.hpp). It grows with the cloud:
// new points extend the Cholesky factor instead of refactoring it. Every operation that
// throws leaves the belief as it was.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <random>
#include <string>

#include "tactex/estimation/belief/direction_grid.hpp"
#include "tactex/estimation/belief/gp_hyperparameter_fit.hpp"
#include "tactex/estimation/belief/gp_hyperparameters.hpp"
#include "tactex/estimation/belief/surface_samples.hpp"
#include "tactex/geometry/triangle_mesh.hpp"
#include "tactex/robot/parameter_list.hpp"

namespace tactex::estimation {

struct ShapeBeliefOptions {
  GpFitOptions fit;
  // The covariance family, one of gpKernelNames(); "squared_exponential" is the paper's.
  // Matern 3/2 follows the outline's edges closer and is calibrated nearer 95% on the held-out
  // tasks (docs/results/belief_calibration.md).
  std::string kernel = "matern32";
  // "fitted": the noise variance is a hyperparameter. "known": it is the sensing's,
  // known_noise_sd^2 + noise_floor_sd^2, not fitted, so that what the kernel cannot follow
  // shows as posterior variance instead of being absorbed as noise.
  std::string noise = "fitted";
  double known_noise_sd = 0.0;  // m, the sensing's noise on a point (ideal mode: 0)
  // m, added in quadrature to a known noise: the jitter that keeps the covariance of dense
  // noise-free points factorizable.
  double noise_floor_sd = 1e-5;
  // The fit may not explain the data with a smoother or calmer surface than these allow. A
  // band of points from one section is fitted best by a long length scale and a small signal
  // variance, which then claims to know the unexplored rest of the object; a floor on the
  // signal's spread (m) and a ceiling on the length scale (chordal, 2 = antipodal) keep the
  // prior over the unexplored surface as wide as objects of this size vary. 0 and 4: no limit.
  double min_signal_sd = 0.0;
  double max_length_scale = 4.0;
  // The centre the radii are measured from (m). Unset: the centroid of the first fitted cloud,
  // which lies inside any object whose surface the cloud samples evenly enough.
  std::optional<Eigen::Vector3d> centre;
  // After addPoints, re-optimize the mean and the overall variance scale (signal and noise
  // together) in closed form: exact in those two directions and O(N^2), no refactorization.
  bool profile_mean_and_scale_on_update = true;
  int exact_sample_limit = 1500;  // grids up to this size are sampled through a Cholesky
  // Random Fourier features of pathwise samples (sine-cosine pairs, so even). The kernel they
  // imply errs by at most about s^2 / sqrt(features) for signal variance s^2, against a spread
  // of about s^2 sqrt(2 / n) in the covariance of n joint samples; the cost grows with the
  // count (bench/sampling_bench.cpp).
  int fourier_features = 1024;
  double sample_jitter = 1e-10;  // relative to the signal variance, added before sampling

  // The scalar fields above (not `fit`, which has its own list, nor `centre`).
  static const robot::ParameterList<ShapeBeliefOptions>& parameters();
  // What the fit holds fixed, from kernel, noise and the noise fields.
  [[nodiscard]] GpModel model() const;
  // Throws robot::InvalidParameter for a field out of its range, an odd feature count, a
  // centre that is not finite, or fit options that do not validate.
  void validate() const;
};

struct BeliefUpdateReport {
  int added_points = 0;
  int total_points = 0;
  double log_marginal_likelihood = 0.0;
};

class ShapeBelief {
 public:
  // Throws robot::InvalidParameter for options that do not validate.
  explicit ShapeBelief(ShapeBeliefOptions options = {});

  // Estimates the centre (unless given), fits the hyperparameters (restarts drawn from rng,
  // warm-started from the current fit when there is one) and factorizes.
  void fit(const Eigen::Matrix3Xd& points, std::mt19937_64& rng);
  // Same with fixed hyperparameters: no optimization.
  void fit(const Eigen::Matrix3Xd& points, const GpHyperparameters& fixed);
  // Appends points with the current hyperparameters (block Cholesky extension: O(N^2 k) for k
  // new points instead of O(N^3)), then profiles mean and scale if the options say so (the
  // mean only with a known noise, whose scale is fixed). On an empty belief this is fit() with
  // default starts and no restarts.
  BeliefUpdateReport addPoints(const Eigen::Matrix3Xd& points);
  // Full-data hyperparameter fit warm-started from the current values, then refactorization.
  void refitHyperparameters(std::mt19937_64& rng);

  [[nodiscard]] bool empty() const { return count_ == 0; }
  [[nodiscard]] int pointCount() const { return static_cast<int>(count_); }
  [[nodiscard]] const Eigen::Vector3d& centre() const { return centre_; }
  [[nodiscard]] const GpHyperparameters& hyperparameters() const { return hyper_; }
  [[nodiscard]] double logMarginalLikelihood() const { return log_likelihood_; }
  [[nodiscard]] const ShapeBeliefOptions& options() const { return options_; }
  [[nodiscard]] const GpModel& model() const { return model_; }
  // Points as (centre + radius * direction); directions are unit columns.
  [[nodiscard]] Eigen::Matrix3Xd directions() const { return directions_.leftCols(count_); }
  [[nodiscard]] Eigen::VectorXd radii() const { return radii_.head(count_); }

  // Posterior mean radius and variance of the latent surface (no measurement noise) along
  // rays from the centre; `directions` need not be normalized. Batched internally.
  void predict(const Eigen::Matrix3Xd& directions, Eigen::VectorXd& mean,
               Eigen::VectorXd& variance) const;

  // Joint posterior samples of the radius on a grid: exact below options().exact_sample_limit
  // directions, pathwise conditioning of random Fourier features above it.
  [[nodiscard]] SurfaceSamples sample(std::shared_ptr<const DirectionGrid> grid, int count,
                                      std::mt19937_64& rng) const;
  [[nodiscard]] SurfaceSamples sampleExact(std::shared_ptr<const DirectionGrid> grid, int count,
                                           std::mt19937_64& rng) const;
  // Wilson et al. (2020): prior draws from shared random Fourier features, corrected by the
  // exact posterior update through the data's Cholesky factor; never factors the grid.
  [[nodiscard]] SurfaceSamples samplePathwise(std::shared_ptr<const DirectionGrid> grid, int count,
                                              std::mt19937_64& rng) const;

  // The mean surface on the grid's triangulation (centre + mean radius * direction).
  [[nodiscard]] geometry::TriangleMesh meanMesh(const DirectionGrid& grid) const;
  // The surface `std_multiple` posterior standard deviations outside the mean (inside for a
  // negative multiple; radii stop at zero): the conservative shape to check collisions with
  // while the belief is uncertain. Throws std::invalid_argument for a non-finite multiple.
  [[nodiscard]] geometry::TriangleMesh surfaceMesh(const DirectionGrid& grid,
                                                   double std_multiple) const;

 private:
  void requireFitted(const char* what) const;
  // The data's bounds (GpHyperparameterBounds::forRadii), the known noise and the options'
  // signal floor and length-scale ceiling.
  [[nodiscard]] GpHyperparameterBounds fitBounds(const Eigen::VectorXd& radii) const;
  void adopt(const Eigen::Vector3d& centre, Eigen::Matrix3Xd directions, Eigen::VectorXd radii,
             const GpHyperparameters& hyper, const GpHyperparameterBounds& bounds);
  [[nodiscard]] Eigen::MatrixXd crossCovariance(const Eigen::Matrix3Xd& queries) const;

  ShapeBeliefOptions options_;
  GpModel model_;
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  Eigen::Index count_ = 0;
  Eigen::Matrix3Xd directions_;  // columns [0, count_) valid
  Eigen::VectorXd radii_;
  Eigen::MatrixXd factor_;  // top-left count_ x count_ lower triangle: Cholesky of K
  Eigen::VectorXd alpha_;   // K^-1 (r - mean)
  GpHyperparameters hyper_;
  GpHyperparameterBounds bounds_;
  double log_likelihood_ = 0.0;
};

}  // namespace tactex::estimation
