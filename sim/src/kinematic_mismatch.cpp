#include "kinematic_mismatch.hpp"

#include <cmath>
#include <cstdint>

#include "tactex/sim/uniform_draws.hpp"

namespace tactex::sim::kinematic {
namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

// The mismatch's own stream: the world's seed and a tag ("mismatch" in ASCII), so it never
// repeats the world's main generator, which is seeded with the seed alone.
std::mt19937_64 mismatchGenerator(std::uint64_t seed) {
  const std::uint64_t tag = 0x6d69736d61746368ULL;
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(tag), static_cast<std::uint32_t>(tag >> 32)};
  return std::mt19937_64(sequence);
}

}  // namespace

Mismatch::Mismatch(const WorldConfig& config)
    : slip_fraction_(config.slip.fraction),
      variation_(config.slip.variation),
      rolling_ratio_(1.0 + config.slip.rolling_ratio_error),
      revolute_sigma_(config.revolute_encoder_noise_sigma),
      axial_wobble_(config.axial_wobble),
      dropout_(config.contact_dropout),
      rng_(mismatchGenerator(config.seed)) {
  // Drawn whether or not they are used, so the stream's later draws do not depend on which
  // mismatch is on.
  stiffness_phase_ = kTwoPi * uniform01(rng_);
  wobble_phase_ = kTwoPi * uniform01(rng_);
}

std::array<double, 2> Mismatch::contactShares(const robot::JointVector& joints) const {
  if (variation_ == 0.0) return {1.0, 1.0};
  // Both rollers are the same part mounted the same way, so their gels are stiffest at the same
  // roller angle; with equal roll rates both contacts then slip alike and the object's rate
  // swings by the full variation. validate() keeps slip_fraction_ * (1 + variation_) <= 1, so
  // with variation on the mean share 1 - slip_fraction_ is positive.
  std::array<double, 2> shares{};
  for (robot::Side side : robot::kBothSides) {
    const double angle = joints[robot::rollJoint(side)] - stiffness_phase_;
    const double slip = slip_fraction_ * (1.0 - variation_ * std::cos(angle));
    shares[robot::index(side)] = (1.0 - slip) / (1.0 - slip_fraction_);
  }
  return shares;
}

double Mismatch::axialOffset() const {
  if (axial_wobble_ == 0.0) return 0.0;
  return axial_wobble_ * std::sin(turned_ + wobble_phase_);
}

void Mismatch::perturbJoints(robot::JointVector& joints) {
  if (revolute_sigma_ == 0.0) return;
  std::normal_distribution<double> noise(0.0, revolute_sigma_);
  for (const int joint : {robot::kWrist, robot::kLeftPitch, robot::kRightPitch, robot::kLeftRoll,
                          robot::kRightRoll}) {
    joints[joint] += noise(rng_);
  }
}

void Mismatch::perturbMap(robot::TactileMap& map) {
  if (dropout_ == 0.0) return;
  if (uniform01(rng_) < dropout_) {
    map.depth.setZero();
    map.valid.setZero();
  }
}

}  // namespace tactex::sim::kinematic
