// Benchmark data: noisy points on three orthogonal bands of a star-shaped surface, the way
// three roller sections touch an object. Shared by the belief and sampling benchmarks.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <random>

namespace tactex::bench {

// Point i lies on band i % 3, the great circle normal to that axis, tilted off it by up to
// `band_half_width` (a tangent offset, in units of the radius), at centre + (r(u) + noise) u.
template <typename SurfaceRadius>
Eigen::Matrix3Xd bandCloud(int count, double band_half_width, double noise_sigma,
                           const Eigen::Vector3d& centre, SurfaceRadius surface_radius,
                           std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  std::uniform_real_distribution<double> offset(-band_half_width, band_half_width);
  std::normal_distribution<double> noise(0.0, noise_sigma);
  Eigen::Matrix3Xd points(3, count);
  for (int i = 0; i < count; ++i) {
    const int band = i % 3;
    const double theta = angle(rng);
    const Eigen::Vector3d u = (std::cos(theta) * Eigen::Vector3d::Unit((band + 1) % 3) +
                               std::sin(theta) * Eigen::Vector3d::Unit((band + 2) % 3) +
                               offset(rng) * Eigen::Vector3d::Unit(band))
                                  .normalized();
    points.col(i) = centre + (surface_radius(u) + noise(rng)) * u;
  }
  return points;
}

}  // namespace tactex::bench
