// Explore-only: the largest sigma. Ties go to the better mean (the lambda -> infinity limit
// of UCB), then to the first index, so with zero variance it agrees with UCB and exploit-only.
#include "builtin_policies.hpp"

namespace tactex::estimation::detail {
namespace {

class ExploreOnlyPolicy final : public AcquisitionPolicy {
 public:
  PolicyChoice chooseOrientation(const Eigen::VectorXd& mean, const Eigen::VectorXd& stddev,
                                 std::mt19937_64& /*rng*/) const override {
    return choose(mean, stddev, 1.0);
  }
  PolicyChoice chooseSection(const Eigen::VectorXd& mean, const Eigen::VectorXd& stddev,
                             std::mt19937_64& /*rng*/) const override {
    return choose(mean, stddev, -1.0);
  }

 private:
  // `sign` +1: a high mean breaks ties (orientations); -1: a low one (sections).
  static PolicyChoice choose(const Eigen::VectorXd& mean, const Eigen::VectorXd& stddev,
                             double sign) {
    const int best = argmaxLexicographic(
        mean.size(), [&](Eigen::Index i) { return stddev[i]; },
        [&](Eigen::Index i) { return sign * mean[i]; });
    return {best, stddev[best]};
  }
};

}  // namespace

void registerExploreOnlyPolicy(PolicyRegistry& registry) {
  registry.registerPolicy<ExploreOnlyPolicy>(
      "explore", "explore only: the largest spread, ties broken by the better mean");
}

}  // namespace tactex::estimation::detail
