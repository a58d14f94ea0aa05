// A centred rectangle as a polar region: its boundary's radius at theta_k = 2 pi k / samples,
// the half extents along x and y. Holes and outlines in the tests are often rectangles.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace tactex::test {

inline Eigen::VectorXd rectangleRadii(double half_x, double half_y, int samples) {
  Eigen::VectorXd radii(samples);
  for (int k = 0; k < samples; ++k) {
    const double theta = 2.0 * M_PI * k / samples;
    radii[k] = std::min(half_x / std::max(std::abs(std::cos(theta)), 1e-12),
                        half_y / std::max(std::abs(std::sin(theta)), 1e-12));
  }
  return radii;
}

}  // namespace tactex::test
