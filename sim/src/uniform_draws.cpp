#include "tactex/sim/uniform_draws.hpp"

#include <cmath>

namespace tactex::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double uniformIn(std::mt19937_64& rng, double low, double high) {
  return low + (high - low) * uniform01(rng);
}

Eigen::Quaterniond uniformRotation(std::mt19937_64& rng) {
  // Shoemake's subgroup algorithm: uniform on SO(3).
  const double u1 = uniform01(rng);
  const double u2 = uniform01(rng) * 2.0 * kPi;
  const double u3 = uniform01(rng) * 2.0 * kPi;
  const double a = std::sqrt(1.0 - u1);
  const double b = std::sqrt(u1);
  return Eigen::Quaterniond(a * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3))
      .normalized();
}

}  // namespace tactex::sim
