// Maximum-likelihood hyperparameters of the shape belief's Gaussian process, by Ipopt with
// analytic gradients (limited-memory Hessian), box bounds, random restarts and warm starts.
// Ipopt searches the length scale and the noise-to-signal ratio (log coordinates); the mean and
// the common scale of both variances are maximized in closed form at each point
// (GpLikelihoodWorkspace::evaluateProfiled), so the result maximizes all four. With a known
// noise variance it searches the length scale and the signal variance, the mean in closed form.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <random>

#include "tactex/estimation/belief/gp_hyperparameters.hpp"
#include "tactex/robot/parameter_list.hpp"

namespace tactex::estimation {

struct GpFitOptions {
  int restarts = 2;               // random starts besides the warm/default start
  int subset_size = 300;          // more points than this: subset search, then a full polish
  int max_iterations = 60;        // per Ipopt run
  int final_max_iterations = 40;  // the full-data polish
  double tolerance = 1e-7;        // Ipopt's relative convergence tolerance (runs on all points)
  // The restarts on half the subset only choose a basin, and the subset's optimum only starts
  // the polish: both loosely converged.
  double restart_tolerance = 1e-2;
  // An Ipopt iteration costs several likelihood evaluations on half the subset (MUMPS and its
  // timing calls); a few iterations tell the basins apart.
  int restart_max_iterations = 6;
  double subset_tolerance = 1e-4;
  // The polish runs in coordinates whitened by the curvature measured on the subset, where
  // Ipopt's gradient g predicts the remaining gain as about |g|^2 / 2: 1e-3 leaves ~1e-6.
  double final_tolerance = 1e-3;

  // Every field above with its range and meaning.
  static const robot::ParameterList<GpFitOptions>& parameters();
  // Throws robot::InvalidParameter for the first field out of its range.
  void validate() const;
};

struct GpFitResult {
  GpHyperparameters hyperparameters;
  double log_marginal_likelihood = 0.0;  // on all the data
  int evaluations = 0;                   // likelihood evaluations on all the data
  int subset_evaluations = 0;
};

// Maximizes the log marginal likelihood of `model`'s kernel over `bounds` (with the noise
// variance pinned to model.known_noise_variance when that is set). Starts from `warm_start` when
// given (and skips the restarts when `options.restarts` is 0), else from a data-driven guess;
// random restarts are drawn log-uniformly within the bounds from `rng`. Up to options.subset_size
// points every start runs on all of them. With more, a random subset of that size is drawn:
// the restarts run on its first half, the best is refined on the whole subset, the curvature
// on both extrapolates to all points, and one Ipopt run on all points in coordinates whitened
// by that curvature polishes the result (a single warm start skips straight to the polish;
// beyond 4 x subset_size points a middle level of sqrt(subset_size x N) points comes first).
// Throws std::invalid_argument for fewer than 4 points, bad input or a known noise variance that
// is not positive and finite (robot::InvalidParameter for options that do not validate), and
// std::runtime_error when no start yields a positive-definite covariance.
GpFitResult fitGpHyperparameters(const Eigen::Matrix3Xd& directions, const Eigen::VectorXd& radii,
                                 const GpHyperparameterBounds& bounds,
                                 const std::optional<GpHyperparameters>& warm_start,
                                 const GpFitOptions& options, std::mt19937_64& rng,
                                 const GpModel& model = {});

}  // namespace tactex::estimation
