// Maximum-likelihood hyperparameters of the shape belief's Gaussian process, by Ipopt with
// analytic gradients (limited-memory Hessian), box bounds, random restarts and warm starts.
// Ipopt searches the length scale and the noise-to-signal ratio (log coordinates); the mean and
// the common scale of both variances are maximized in closed form at each point
// (GpLikelihoodWorkspace::evaluateProfiled), so the result maximizes all four.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <random>

#include "tactex/estimation/gp_hyperparameters.hpp"

namespace tactex::estimation {

struct GpFitOptions {
  int restarts = 2;               // random starts besides the warm/default start
  int subset_size = 300;          // restarts run on a random subset of this many points
  int max_iterations = 60;        // per Ipopt run
  int final_max_iterations = 40;  // the full-data polish
  double tolerance = 1e-7;        // Ipopt's relative convergence tolerance (runs on all points)
  // Restarts on the subset only choose the start of the polish: loosely converged.
  double subset_tolerance = 1e-4;
  // The polish runs in curvature-scaled coordinates, where Ipopt's scaled gradient g predicts
  // the remaining gain as about |g|^2 / 2: 1e-3 leaves about 1e-6 of log likelihood.
  double final_tolerance = 1e-3;
};

struct GpFitResult {
  GpHyperparameters hyperparameters;
  double log_marginal_likelihood = 0.0;  // on all the data
  int evaluations = 0;                   // likelihood evaluations on all the data
  int subset_evaluations = 0;
};

// Maximizes the log marginal likelihood over `bounds`. Starts from `warm_start` when given (and
// skips the restarts when `options.restarts` is 0), else from a data-driven guess; random
// restarts are drawn log-uniformly within the bounds from `rng`. With more points than
// options.subset_size the restarts run on a random subset and only the best start is polished
// on all points, in coordinates scaled by the curvature measured on the subset (and the
// subset only measures that curvature for a single warm start). Throws std::invalid_argument for
// fewer than 4 points or bad input, and std::runtime_error when no start yields a positive-definite
// covariance.
GpFitResult fitGpHyperparameters(const Eigen::Matrix3Xd& directions, const Eigen::VectorXd& radii,
                                 const GpHyperparameterBounds& bounds,
                                 const std::optional<GpHyperparameters>& warm_start,
                                 const GpFitOptions& options, std::mt19937_64& rng);

}  // namespace tactex::estimation
