// Uniform random draws for the simulator's generators.
#pragma once

#include <Eigen/Geometry>
#include <random>

namespace tactex::sim {

// Uniform draws from raw generator output, so a seed means the same object with every
// standard library (std::uniform_real_distribution is implementation-defined).
[[nodiscard]] double uniform01(std::mt19937_64& rng);
[[nodiscard]] double uniformIn(std::mt19937_64& rng, double low, double high);
[[nodiscard]] Eigen::Quaterniond uniformRotation(std::mt19937_64& rng);

}  // namespace tactex::sim
