// Policies by name: a policy registered here, outside the library, is chosen by its name like
// the built-in ones; unknown names are refused with the names that are registered.
#include "tactex/estimation/scoring/acquisition_policy.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "scoring/test_shapes.hpp"
#include "tactex/estimation/scoring/acquisition.hpp"

namespace tactex::estimation {
namespace {

// Test-only: the last candidate, or with a lambda above 1 the first; ranking value lambda.
class LastCandidate final : public AcquisitionPolicy {
 public:
  explicit LastCandidate(const AcquisitionSettings& settings) : lambda_(settings.lambda) {}
  PolicyChoice chooseOrientation(const Eigen::VectorXd& mean, const Eigen::VectorXd& /*stddev*/,
                                 std::mt19937_64& /*rng*/) const override {
    return pick(mean.size());
  }
  PolicyChoice chooseSection(const Eigen::VectorXd& mean, const Eigen::VectorXd& /*stddev*/,
                             std::mt19937_64& /*rng*/) const override {
    return pick(mean.size());
  }

 private:
  PolicyChoice pick(Eigen::Index n) const {
    return {lambda_ > 1.0 ? 0 : static_cast<int>(n) - 1, lambda_};
  }
  double lambda_;
};

// Test-only: an index outside the candidates.
class OutOfRange final : public AcquisitionPolicy {
 public:
  PolicyChoice chooseOrientation(const Eigen::VectorXd& mean, const Eigen::VectorXd& /*stddev*/,
                                 std::mt19937_64& /*rng*/) const override {
    return {static_cast<int>(mean.size()), 0.0};
  }
  PolicyChoice chooseSection(const Eigen::VectorXd& /*mean*/, const Eigen::VectorXd& /*stddev*/,
                             std::mt19937_64& /*rng*/) const override {
    return {-1, 0.0};
  }
};

// Registers a policy for the length of a test.
class Registration {
 public:
  template <typename T>
  static Registration of(const std::string& name, std::vector<std::string> aliases = {}) {
    acquisitionPolicies().registerPolicy<T>(name, "test only", std::move(aliases));
    return Registration(name);
  }
  Registration(Registration&& other) noexcept : name_(std::move(other.name_)) {
    other.name_.clear();
  }
  Registration(const Registration&) = delete;
  Registration& operator=(const Registration&) = delete;
  Registration& operator=(Registration&&) = delete;
  ~Registration() {
    if (!name_.empty()) acquisitionPolicies().unregisterPolicy(name_);
  }

 private:
  explicit Registration(std::string name) : name_(std::move(name)) {}
  std::string name_;
};

std::string messageOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

bool listed(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

TEST(AcquisitionPolicy, BuiltInPoliciesAreRegisteredInOrderWithTheirAliases) {
  const PolicyRegistry& policies = acquisitionPolicies();
  const std::vector<std::string> builtin{"ucb", "exploit", "explore", "random"};
  const std::vector<std::string> names = policies.names();
  ASSERT_GE(names.size(), builtin.size());
  EXPECT_TRUE(std::equal(builtin.begin(), builtin.end(), names.begin()));
  const std::vector<std::string> accepted = policies.acceptedNames();
  ASSERT_GE(accepted.size(), 2U);
  EXPECT_EQ(accepted[0], "ucb");
  EXPECT_EQ(accepted[1], "bo");
  for (const PolicyManifest& manifest : policies.manifests()) {
    EXPECT_FALSE(manifest.description.empty()) << manifest.name;
  }
}

TEST(AcquisitionPolicy, APolicyRegisteredHereIsChosenByName) {
  const Registration registration = Registration::of<LastCandidate>("last-candidate", {"last"});
  const PolicyRegistry& policies = acquisitionPolicies();
  EXPECT_TRUE(policies.contains("last-candidate"));
  EXPECT_EQ(policies.canonicalName("last"), "last-candidate");
  EXPECT_TRUE(listed(AcquisitionSettings::parameters().info("policy").choices, "last"));

  std::mt19937_64 rng(3);
  const Eigen::VectorXd mean = (Eigen::VectorXd(4) << 0.004, 0.001, 0.0, -0.002).finished();
  const Eigen::VectorXd stddev = Eigen::VectorXd::Zero(4);
  // UCB takes the best mean; the test policy the last candidate, or the first above lambda 1.
  EXPECT_EQ(chooseOrientation(mean, stddev, {"ucb", 1.0}, rng), 0);
  EXPECT_EQ(chooseOrientation(mean, stddev, {"last-candidate", 1.0}, rng), 3);
  EXPECT_EQ(chooseSection(mean, stddev, {"last", 0.5}, rng), 3);
  EXPECT_EQ(chooseSection(mean, stddev, {"last", 2.0}, rng), 0);

  // Through the whole step, on a sphere in a roomy hole.
  const auto grid = std::make_shared<const DirectionGrid>(DirectionGrid::latLong(16, 8));
  FitScorer scorer(robot::HoleContour::circle(0.02), grid, OrientationGrid::tiltGrid(30.0, 30.0));
  const SurfaceSamples samples = testing::exactSamples(
      grid, [](const Eigen::Vector3d&) { return 0.015; }, 3);
  const OrientationScores scores = scorer.scoreOrientations(samples);
  const SectionChoice choice = acquire(scorer, scores, samples, {"last", 0.25}, rng);
  EXPECT_EQ(choice.policy, "last-candidate");
  EXPECT_EQ(choice.orientation_index, scorer.orientations().size() - 1);
  const SectionScores sections = scorer.scoreSections(samples, choice.orientation_index);
  EXPECT_EQ(choice.section_index, sections.size() - 1);
  EXPECT_EQ(choice.orientation_acquisition, 0.25);
  EXPECT_EQ(choice.section_acquisition, 0.25);
}

TEST(AcquisitionPolicy, UnknownNamesAreRefusedWithTheRegisteredOnes) {
  const std::string expected =
      "AcquisitionSettings.policy = 'greedy', expected one of: ucb, bo, exploit, explore, random";
  EXPECT_EQ(messageOf([] { (void)acquisitionPolicies().canonicalName("greedy"); }), expected);
  std::mt19937_64 rng(1);
  const Eigen::VectorXd three = Eigen::VectorXd::Zero(3);
  EXPECT_EQ(messageOf([&] {
              (void)chooseOrientation(three, three, {"greedy", 1.0}, rng);
            }),
            expected);
  EXPECT_THROW((void)acquisitionPolicies().create({"greedy", 1.0}), robot::InvalidParameter);

  // Once registered the name is accepted and listed; once removed it is refused again.
  {
    const Registration registration = Registration::of<LastCandidate>("greedy");
    EXPECT_NO_THROW((void)chooseOrientation(three, three, {"greedy", 1.0}, rng));
    EXPECT_NE(messageOf([] {
                (void)acquisitionPolicies().canonicalName("gready");
              }).find("random, greedy"),
              std::string::npos);
  }
  EXPECT_EQ(messageOf([] { (void)acquisitionPolicies().canonicalName("greedy"); }), expected);
}

TEST(AcquisitionPolicy, NamesAreTakenOnceAndChoicesStayWithinTheCandidates) {
  EXPECT_THROW(acquisitionPolicies().registerPolicy<LastCandidate>("ucb"), std::logic_error);
  EXPECT_THROW(acquisitionPolicies().registerPolicy<LastCandidate>("mine", "", {"bo"}),
               std::logic_error);
  EXPECT_FALSE(acquisitionPolicies().contains("mine"));
  EXPECT_THROW(acquisitionPolicies().registerBuilder({"empty", "", {}}, PolicyBuilder()),
               std::logic_error);
  EXPECT_FALSE(acquisitionPolicies().unregisterPolicy("bo"));  // an alias, not a name

  const Registration registration = Registration::of<OutOfRange>("out-of-range");
  std::mt19937_64 rng(1);
  const Eigen::VectorXd three = Eigen::VectorXd::Zero(3);
  EXPECT_THROW((void)chooseOrientation(three, three, {"out-of-range", 1.0}, rng), std::logic_error);
  EXPECT_THROW((void)chooseSection(three, three, {"out-of-range", 1.0}, rng), std::logic_error);
}

}  // namespace
}  // namespace tactex::estimation
