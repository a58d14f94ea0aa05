// Upper confidence bound (paper eq. 5 and 6):
//   orientation* = argmax_o  mu(S_ori)(o) + lambda sigma(S_ori)(o)
//   section*     = argmax_l -mu(S_section)(o*, l) + lambda sigma(S_section)(o*, l)
// Ties go to the larger sigma (the lambda -> 0+ limit), then to the first index.
#include "builtin_policies.hpp"

namespace tactex::estimation::detail {
namespace {

class UcbPolicy final : public AcquisitionPolicy {
 public:
  explicit UcbPolicy(const AcquisitionSettings& settings) : lambda_(settings.lambda) {}

  PolicyChoice chooseOrientation(const Eigen::VectorXd& mean, const Eigen::VectorXd& stddev,
                                 std::mt19937_64& /*rng*/) const override {
    return choose(mean, stddev, 1.0);
  }
  PolicyChoice chooseSection(const Eigen::VectorXd& mean, const Eigen::VectorXd& stddev,
                             std::mt19937_64& /*rng*/) const override {
    return choose(mean, stddev, -1.0);
  }

 private:
  // `sign` +1: a high mean is sought (orientations); -1: a low one (sections).
  PolicyChoice choose(const Eigen::VectorXd& mean, const Eigen::VectorXd& stddev,
                      double sign) const {
    const auto bound = [&](Eigen::Index i) { return sign * mean[i] + lambda_ * stddev[i]; };
    const int best =
        argmaxLexicographic(mean.size(), bound, [&](Eigen::Index i) { return stddev[i]; });
    return {best, bound(best)};
  }

  double lambda_;
};

}  // namespace

void registerUcbPolicy(PolicyRegistry& registry) {
  registry.registerPolicy<UcbPolicy>(
      "ucb", "upper confidence bound: mean plus lambda standard deviations (eq. 5 and 6)", {"bo"});
}

}  // namespace tactex::estimation::detail
