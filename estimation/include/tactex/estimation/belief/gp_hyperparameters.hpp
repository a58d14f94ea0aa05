// Hyperparameters of the shape belief's Gaussian process r = f(u) over unit directions u: a
// kernel on the chordal distance |u - v| (gp_kernel.hpp: the family is chosen, its length
// scale and variance fitted), a constant prior mean and white noise. On unit vectors
// |u - v|^2 = 2 - 2 u.v, so the kernel wraps in azimuth and has no special poles.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "tactex/estimation/belief/gp_kernel.hpp"

namespace tactex::estimation {

struct GpHyperparameters {
  double length_scale = 0.5;      // chordal distance between unit directions (dimensionless)
  double signal_variance = 1e-6;  // m^2, prior variance of the radius about the mean
  double noise_variance = 1e-6;   // m^2, variance of a measured radius about the surface
  double mean = 0.02;             // m, constant prior mean radius
};

// What the fit holds fixed: the kernel family and, when the sensing's noise is known, the
// observation noise variance (m^2). A known noise makes a misfit of the model show as signal
// variance (wide bands where the data disagree with a smooth radius) instead of being
// absorbed as noise while the latent surface stays confident.
struct GpModel {
  GpKernel kernel = GpKernel::kSquaredExponential;
  std::optional<double> known_noise_variance;
};

// Box bounds for the fit. Variances are searched in log space, the mean linearly.
struct GpHyperparameterBounds {
  double min_length_scale = 0.03;
  double max_length_scale = 4.0;
  double min_signal_variance = 1e-14;
  double max_signal_variance = 1.0;
  double min_noise_variance = 1e-14;
  double max_noise_variance = 1.0;
  double min_mean = 0.0;
  double max_mean = 1.0;

  // Bounds scaled to a set of radii (m): variances from 1e-10 R^2 (noise) or 1e-8 R^2
  // (signal) up to R^2, mean in [0, 2R], R the largest radius.
  static GpHyperparameterBounds forRadii(const Eigen::VectorXd& radii);

  // Throws std::invalid_argument naming the first hyperparameter outside these bounds.
  void require(const GpHyperparameters& h) const;
  [[nodiscard]] GpHyperparameters clamp(GpHyperparameters h) const;
};

}  // namespace tactex::estimation
