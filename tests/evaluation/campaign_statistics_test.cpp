// The numbers of a campaign report: quantiles, per-policy summaries, paired t-tests (p from
// Boost.Math, checked here against a numerical integral of Student's t density), success
// against noise.
#include "tactex/evaluation/campaign_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace tactex::evaluation {
namespace {

MissionRecord record(const std::string& policy, std::uint64_t object, int grasp, int steps,
                     bool success, double depth_noise = 0.0) {
  MissionRecord r;
  r.policy = policy;
  r.mission.object = object;
  r.mission.grasp = grasp;
  r.mission.depth_noise = depth_noise;
  r.steps = steps;
  r.success = success;
  r.step1_success = success && steps == 1;
  r.outcome = success ? "success" : "failure";
  return r;
}

// Two-sided tail of Student's t with `dof` degrees of freedom beyond |t|, by Simpson's rule on
// the density (the tail past 400 is below 1e-15 for dof >= 5).
double studentTail(double t, double dof) {
  const double norm =
      std::exp(std::lgamma((dof + 1.0) / 2.0) - std::lgamma(dof / 2.0)) / std::sqrt(dof * M_PI);
  const auto density = [&](double x) { return norm * std::pow(1.0 + x * x / dof, -(dof + 1) / 2); };
  const double a = std::fabs(t);
  const double b = 400.0;
  const int n = 400000;
  const double h = (b - a) / n;
  double sum = density(a) + density(b);
  for (int i = 1; i < n; ++i)
    sum += density(a + i * h) * (i % 2 == 1 ? 4.0 : 2.0);
  return 2.0 * sum * h / 3.0;
}

StepRecord stepWith(double fit_probability, double true_error) {
  StepRecord step;
  step.best_fit_probability = fit_probability;
  step.best_true_error = true_error;
  return step;
}

TEST(CampaignStatistics, FitCalibrationCountsTheStepsThatTrulyFitPerProbabilityBin) {
  MissionRecord a = record("bo", 0, 0, 3, false);
  a.step_records = {stepWith(0.05, 0.004), stepWith(0.85, 0.001), stepWith(0.95, 0.003)};
  MissionRecord b = record("random", 1, 0, 3, true);
  // 1.0 falls into the last bin; a step with an unknown truth (-1) is left out.
  b.step_records = {stepWith(1.0, 0.0015), stepWith(0.81, 0.0025), stepWith(0.5, -1.0)};
  const std::vector<FitCalibrationBin> bins = fitProbabilityCalibration({a, b}, 0.002, 10);
  ASSERT_EQ(bins.size(), 10U);
  EXPECT_DOUBLE_EQ(bins[8].low, 0.8);
  EXPECT_DOUBLE_EQ(bins[8].high, 0.9);
  EXPECT_EQ(bins[0].steps, 1);
  EXPECT_EQ(bins[0].truly_fit, 0);
  EXPECT_EQ(bins[8].steps, 2);  // 0.85 fits (1 mm), 0.81 does not (2.5 mm)
  EXPECT_EQ(bins[8].truly_fit, 1);
  EXPECT_DOUBLE_EQ(bins[8].mean_fit_probability, 0.83);
  EXPECT_EQ(bins[9].steps, 2);  // 0.95 misses (3 mm), 1.0 fits (1.5 mm)
  EXPECT_EQ(bins[9].truly_fit, 1);
  EXPECT_EQ(bins[5].steps, 0);
  EXPECT_TRUE(std::isnan(bins[5].mean_fit_probability));
  EXPECT_THROW((void)fitProbabilityCalibration({a}, 0.0, 10), std::invalid_argument);
  EXPECT_THROW((void)fitProbabilityCalibration({a}, 0.002, 0), std::invalid_argument);
}

TEST(CampaignStatistics, QuantilesInterpolateBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(quantile({10, 1, 3, 2, 4}, 0.25), 2.0);
  EXPECT_DOUBLE_EQ(quantile({10, 1, 3, 2, 4}, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile({10, 1, 3, 2, 4}, 0.75), 4.0);
  EXPECT_DOUBLE_EQ(quantile({1, 2}, 0.5), 1.5);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4}, 0.25), 1.75);
  EXPECT_THROW((void)quantile({}, 0.5), std::invalid_argument);
  EXPECT_THROW((void)quantile({1.0}, 1.5), std::invalid_argument);
}

TEST(CampaignStatistics, PairedTTestMatchesTheFormulaAndStudentsT) {
  const std::vector<double> a{3, 4, 2, 5, 6, 3, 4, 7};
  const std::vector<double> b{2, 4, 1, 3, 5, 2, 4, 4};
  const PairedTest test = pairedTTest(a, b);
  // Differences 1 0 1 2 1 1 0 3: mean 9/8, sum of squared deviations 6.875 over 7.
  const double t = 1.125 / std::sqrt(6.875 / 7.0 / 8.0);
  EXPECT_EQ(test.pairs, 8);
  EXPECT_DOUBLE_EQ(test.mean_difference, 1.125);
  EXPECT_NEAR(test.t, t, 1e-12);
  EXPECT_NEAR(test.p_two_sided, studentTail(t, 7.0), 1e-7);
  EXPECT_GT(test.p_two_sided, 0.01);  // tables: t(0.99, 7) = 3.50, t(0.98, 7) = 3.00
  EXPECT_LT(test.p_two_sided, 0.02);
  const PairedTest reversed = pairedTTest(b, a);
  EXPECT_DOUBLE_EQ(reversed.t, -test.t);
  EXPECT_DOUBLE_EQ(reversed.p_two_sided, test.p_two_sided);
}

TEST(CampaignStatistics, PairedTTestWithoutSpreadOrPairs) {
  EXPECT_EQ(pairedTTest({1, 2, 3}, {1, 2, 3}).p_two_sided, 1.0);
  const PairedTest shifted = pairedTTest({2, 3, 4}, {1, 2, 3});
  EXPECT_TRUE(std::isinf(shifted.t) && shifted.t > 0.0);
  EXPECT_EQ(shifted.p_two_sided, 0.0);
  EXPECT_TRUE(std::isnan(pairedTTest({1}, {2}).t));
  EXPECT_THROW((void)pairedTTest({1, 2}, {1}), std::invalid_argument);
}

TEST(CampaignStatistics, PoliciesAreSummarizedWithFailuresCountedAsTheBudget) {
  const std::vector<MissionRecord> records{
      record("bo", 0, 0, 1, true),      record("bo", 0, 36, 3, true),
      record("bo", 1, 0, 4, false),     record("random", 0, 0, 2, true),
      record("random", 0, 36, 5, true), record("random", 1, 0, 10, false)};
  const auto summaries = summarizePolicies(records, {"bo", "random", "absent"}, 10);
  ASSERT_EQ(summaries.size(), 3U);
  const PolicySummary& bo = summaries[0];
  EXPECT_EQ(bo.missions, 3);
  EXPECT_EQ(bo.successes, 2);
  EXPECT_EQ(bo.step1_successes, 1);
  EXPECT_DOUBLE_EQ(bo.success_rate, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(bo.mean_steps_successes, 2.0);
  EXPECT_DOUBLE_EQ(bo.mean_steps_failures_as_budget, (1.0 + 3.0 + 10.0) / 3.0);
  EXPECT_DOUBLE_EQ(bo.median_steps, 3.0);
  EXPECT_DOUBLE_EQ(bo.lower_quartile_steps, 2.0);
  EXPECT_DOUBLE_EQ(bo.upper_quartile_steps, 6.5);
  EXPECT_EQ(summaries[2].missions, 0);
  EXPECT_TRUE(std::isnan(summaries[2].mean_steps_successes));
}

TEST(CampaignStatistics, TestsPairMissionsByObjectGraspAndNoise) {
  // In no particular order, with a bo mission that random lacks.
  const std::vector<MissionRecord> records{
      record("random", 1, 0, 6, true),  record("bo", 0, 0, 2, true),
      record("random", 0, 36, 4, true), record("bo", 1, 0, 3, true),
      record("bo", 0, 36, 2, true),     record("random", 0, 0, 5, true),
      record("bo", 2, 0, 1, true)};
  const std::vector<PairedTest> tests = pairedTests(records, {"bo", "random"}, "bo", 10);
  ASSERT_EQ(tests.size(), 1U);
  EXPECT_EQ(tests[0].policy, "random");
  EXPECT_EQ(tests[0].reference, "bo");
  EXPECT_EQ(tests[0].pairs, 3);
  const PairedTest direct = pairedTTest({5, 4, 6}, {2, 2, 3});
  EXPECT_DOUBLE_EQ(tests[0].mean_difference, direct.mean_difference);
  EXPECT_DOUBLE_EQ(tests[0].t, direct.t);
  EXPECT_THROW((void)pairedTests(records, {"bo", "random"}, "ucb", 10), std::invalid_argument);
}

TEST(CampaignStatistics, SuccessAgainstNoiseIsPerLevel) {
  const std::vector<MissionRecord> records{
      record("bo", 0, 0, 1, true, 0.004), record("bo", 0, 36, 1, false, 0.004),
      record("bo", 0, 0, 1, true, 0.0), record("random", 0, 0, 1, false, 0.0)};
  const auto curves = successAgainstNoise(records, {"bo", "random"}, NoiseKind::kDepth);
  ASSERT_EQ(curves.size(), 2U);
  EXPECT_EQ(curves[0].noise, (std::vector<double>{0.0, 0.004}));
  EXPECT_EQ(curves[0].success_rate, (std::vector<double>{1.0, 0.5}));
  EXPECT_EQ(curves[0].missions, (std::vector<int>{1, 2}));
  EXPECT_EQ(curves[1].success_rate, (std::vector<double>{0.0}));
}

}  // namespace
}  // namespace tactex::evaluation
