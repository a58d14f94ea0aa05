// EVALUATION code: the numbers of a campaign report, per policy, from the mission records:
// success rates, exploration steps (median, quartiles, means), paired t-tests against a
// reference policy, success against noise.
//
// A mission that failed counts the budget's steps where the statistic says "failures as the
// budget" (the paper's figures count steps to success, which a failure never reached);
// exceptions, timeouts and dead workers are failures.
#pragma once

#include <string>
#include <vector>

#include "tactex/evaluation/campaign_store.hpp"

namespace tactex::evaluation {

struct PolicySummary {
  std::string policy;
  int missions = 0;
  int successes = 0;
  int step1_successes = 0;
  int errors = 0;  // exceptions and dead workers
  int timeouts = 0;
  int stops = 0;                  // missions whose stopping condition said stop
  int stops_truth_disagreed = 0;  // of which the truth did not fit at the stop
  double success_rate = 0.0;      // successes / missions
  // Steps with failures counted as the budget.
  double median_steps = 0.0;
  double lower_quartile_steps = 0.0;
  double upper_quartile_steps = 0.0;
  double mean_steps_failures_as_budget = 0.0;
  double mean_steps_successes = 0.0;  // NaN without a success
};

// Paired-samples t-test of `policy` against `reference` on steps with failures counted as the
// budget, pairs matched by (object, grasp, depth noise, cloud noise).
struct PairedTest {
  std::string policy;
  std::string reference;
  int pairs = 0;
  double mean_difference = 0.0;  // policy - reference (steps); > 0: the policy needs more
  double t = 0.0;                // NaN with fewer than 2 pairs
  double p_two_sided = 1.0;      // from Student's t with pairs - 1 degrees of freedom
};

// One success rate per noise level.
struct NoiseCurve {
  std::string policy;
  std::vector<double> noise;  // m, ascending
  std::vector<double> success_rate;
  std::vector<int> missions;
};

enum class NoiseKind { kDepth, kCloud };

// The steps a statistic counts for a record: its steps when it succeeded, else the budget.
[[nodiscard]] double stepsFailuresAsBudget(const MissionRecord& record, int budget);

// The p-quantile of `values` (need not be sorted), interpolating linearly between order
// statistics: position p (n - 1). Throws std::invalid_argument for no values or p outside [0, 1].
[[nodiscard]] double quantile(std::vector<double> values, double p);

// Per policy in `policies`' order; a policy without records gets missions = 0.
[[nodiscard]] std::vector<PolicySummary> summarizePolicies(
    const std::vector<MissionRecord>& records, const std::vector<std::string>& policies,
    int budget);

// t = mean(d) / (sd(d) / sqrt(n)) over the differences d = a - b, two-sided p from Boost.Math's
// Student's t. Throws std::invalid_argument for lists of different lengths. With n < 2, t and p
// are NaN; with no spread, t is 0 (p = 1) for no difference and +-infinity (p = 0) otherwise.
[[nodiscard]] PairedTest pairedTTest(const std::vector<double>& a, const std::vector<double>& b);

// Every policy but the reference against it. Throws std::invalid_argument when `reference` is
// not among `policies`.
[[nodiscard]] std::vector<PairedTest> pairedTests(const std::vector<MissionRecord>& records,
                                                  const std::vector<std::string>& policies,
                                                  const std::string& reference, int budget);

// Success rate per level of one noise, over everything else, per policy.
[[nodiscard]] std::vector<NoiseCurve> successAgainstNoise(const std::vector<MissionRecord>& records,
                                                          const std::vector<std::string>& policies,
                                                          NoiseKind kind);

// How often the belief's best orientation truly fits, by the fit probability the belief gave
// it, over every recorded exploration step whose truth is known: the calibration the deployable
// stop relies on. A calibrated belief's steps in [0.8, 0.9) truly fit 80-90% of the time.
struct FitCalibrationBin {
  double low = 0.0;  // fit probabilities in [low, high); the last bin includes 1
  double high = 0.0;
  int steps = 0;
  int truly_fit = 0;  // steps whose best orientation's true error is below the tolerance
  double mean_fit_probability = 0.0;  // NaN without a step
};

// `bins` equal bins over [0, 1]; a step truly fits when its best_true_error (m) is below
// `tolerance`. Throws std::invalid_argument for bins < 1 or a tolerance that is not positive.
[[nodiscard]] std::vector<FitCalibrationBin> fitProbabilityCalibration(
    const std::vector<MissionRecord>& records, double tolerance, int bins);

}  // namespace tactex::evaluation
