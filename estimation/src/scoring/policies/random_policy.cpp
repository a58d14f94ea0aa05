// Random: every candidate equally likely, drawn from the caller's generator; its ranking value
// is 0.
#include "builtin_policies.hpp"

namespace tactex::estimation::detail {
namespace {

class RandomPolicy final : public AcquisitionPolicy {
 public:
  PolicyChoice chooseOrientation(const Eigen::VectorXd& mean, const Eigen::VectorXd& /*stddev*/,
                                 std::mt19937_64& rng) const override {
    return draw(mean.size(), rng);
  }
  PolicyChoice chooseSection(const Eigen::VectorXd& mean, const Eigen::VectorXd& /*stddev*/,
                             std::mt19937_64& rng) const override {
    return draw(mean.size(), rng);
  }

 private:
  static PolicyChoice draw(Eigen::Index n, std::mt19937_64& rng) {
    return {static_cast<int>(std::uniform_int_distribution<Eigen::Index>(0, n - 1)(rng)), 0.0};
  }
};

}  // namespace

void registerRandomPolicy(PolicyRegistry& registry) {
  registry.registerPolicy<RandomPolicy>("random", "uniformly random orientation and section");
}

}  // namespace tactex::estimation::detail
