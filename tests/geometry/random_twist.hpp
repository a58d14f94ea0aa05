// Random twists for the SE(3) and pose-graph tests: Gaussian rotation (rad) and translation (m)
// components with the given standard deviations.
#pragma once

#include <random>

#include "tactex/geometry/se3.hpp"

namespace tactex::geometry::testing {

inline Vector6d randomTwist(std::mt19937_64& rng, double rotation, double translation) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  Vector6d twist;
  for (int i = 0; i < 3; ++i)
    twist[i] = rotation * gauss(rng);
  for (int i = 3; i < 6; ++i)
    twist[i] = translation * gauss(rng);
  return twist;
}

}  // namespace tactex::geometry::testing
