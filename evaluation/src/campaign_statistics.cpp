// EVALUATION code: campaign statistics (see the header).
#include "tactex/evaluation/campaign_statistics.hpp"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <tuple>

namespace tactex::evaluation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (const double v : values)
    sum += v;
  return values.empty() ? kNaN : sum / static_cast<double>(values.size());
}

using PairKey = std::tuple<std::uint64_t, int, double, double>;

PairKey pairKey(const MissionRecord& record) {
  return {record.mission.object, record.mission.grasp, record.mission.depth_noise,
          record.mission.cloud_noise};
}

}  // namespace

double stepsFailuresAsBudget(const MissionRecord& record, int budget) {
  return record.success ? static_cast<double>(record.steps) : static_cast<double>(budget);
}

double quantile(std::vector<double> values, double p) {
  if (values.empty()) throw std::invalid_argument("quantile of no values");
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("quantile: p outside [0, 1]");
  std::sort(values.begin(), values.end());
  const double position = p * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return values[below] + fraction * (values[above] - values[below]);
}

std::vector<PolicySummary> summarizePolicies(const std::vector<MissionRecord>& records,
                                             const std::vector<std::string>& policies, int budget) {
  std::vector<PolicySummary> summaries;
  for (const std::string& policy : policies) {
    PolicySummary s;
    s.policy = policy;
    std::vector<double> steps;
    std::vector<double> success_steps;
    for (const MissionRecord& r : records) {
      if (r.policy != policy) continue;
      ++s.missions;
      s.successes += r.success ? 1 : 0;
      s.step1_successes += r.step1_success ? 1 : 0;
      s.errors += r.outcome == "error" ? 1 : 0;
      s.timeouts += r.outcome == "timeout" ? 1 : 0;
      if (r.stopped_at_step) {
        ++s.stops;
        if (r.truth_agreed_at_stop && !*r.truth_agreed_at_stop) ++s.stops_truth_disagreed;
      }
      steps.push_back(stepsFailuresAsBudget(r, budget));
      if (r.success) success_steps.push_back(r.steps);
    }
    if (s.missions > 0) {
      s.success_rate = static_cast<double>(s.successes) / s.missions;
      s.median_steps = quantile(steps, 0.5);
      s.lower_quartile_steps = quantile(steps, 0.25);
      s.upper_quartile_steps = quantile(steps, 0.75);
      s.mean_steps_failures_as_budget = mean(steps);
    }
    s.mean_steps_successes = mean(success_steps);
    summaries.push_back(s);
  }
  return summaries;
}

PairedTest pairedTTest(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) {
    throw std::invalid_argument("paired t-test: " + std::to_string(a.size()) + " against " +
                                std::to_string(b.size()) + " values");
  }
  PairedTest test;
  test.pairs = static_cast<int>(a.size());
  std::vector<double> difference(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    difference[i] = a[i] - b[i];
  test.mean_difference = mean(difference);
  if (test.pairs < 2) {
    test.t = kNaN;
    test.p_two_sided = kNaN;
    return test;
  }
  double squares = 0.0;
  for (const double d : difference)
    squares += (d - test.mean_difference) * (d - test.mean_difference);
  const double n = static_cast<double>(test.pairs);
  const double standard_error = std::sqrt(squares / (n - 1.0) / n);
  if (standard_error == 0.0) {
    const bool same = test.mean_difference == 0.0;
    test.t =
        same ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), test.mean_difference);
    test.p_two_sided = same ? 1.0 : 0.0;
    return test;
  }
  test.t = test.mean_difference / standard_error;
  const boost::math::students_t distribution(n - 1.0);
  test.p_two_sided =
      2.0 * boost::math::cdf(boost::math::complement(distribution, std::fabs(test.t)));
  return test;
}

std::vector<PairedTest> pairedTests(const std::vector<MissionRecord>& records,
                                    const std::vector<std::string>& policies,
                                    const std::string& reference, int budget) {
  if (std::find(policies.begin(), policies.end(), reference) == policies.end()) {
    throw std::invalid_argument("reference policy '" + reference + "' is not in the campaign");
  }
  std::map<PairKey, double> reference_steps;
  for (const MissionRecord& r : records) {
    if (r.policy == reference) reference_steps[pairKey(r)] = stepsFailuresAsBudget(r, budget);
  }
  std::vector<PairedTest> tests;
  for (const std::string& policy : policies) {
    if (policy == reference) continue;
    std::vector<double> a;
    std::vector<double> b;
    for (const MissionRecord& r : records) {
      if (r.policy != policy) continue;
      const auto it = reference_steps.find(pairKey(r));
      if (it == reference_steps.end()) continue;
      a.push_back(stepsFailuresAsBudget(r, budget));
      b.push_back(it->second);
    }
    PairedTest test = pairedTTest(a, b);
    test.policy = policy;
    test.reference = reference;
    tests.push_back(test);
  }
  return tests;
}

std::vector<NoiseCurve> successAgainstNoise(const std::vector<MissionRecord>& records,
                                            const std::vector<std::string>& policies,
                                            NoiseKind kind) {
  std::vector<NoiseCurve> curves;
  for (const std::string& policy : policies) {
    std::map<double, std::pair<int, int>> by_level;  // level -> (successes, missions)
    for (const MissionRecord& r : records) {
      if (r.policy != policy) continue;
      const double level =
          kind == NoiseKind::kDepth ? r.mission.depth_noise : r.mission.cloud_noise;
      auto& [successes, missions] = by_level[level];
      successes += r.success ? 1 : 0;
      ++missions;
    }
    NoiseCurve curve;
    curve.policy = policy;
    for (const auto& [level, counts] : by_level) {
      curve.noise.push_back(level);
      curve.success_rate.push_back(static_cast<double>(counts.first) / counts.second);
      curve.missions.push_back(counts.second);
    }
    curves.push_back(curve);
  }
  return curves;
}

std::vector<FitCalibrationBin> fitProbabilityCalibration(const std::vector<MissionRecord>& records,
                                                         double tolerance, int bins) {
  if (bins < 1) throw std::invalid_argument("fitProbabilityCalibration: bins must be >= 1");
  if (!(tolerance > 0.0)) {
    throw std::invalid_argument("fitProbabilityCalibration: tolerance must be > 0");
  }
  std::vector<FitCalibrationBin> calibration(static_cast<std::size_t>(bins));
  for (std::size_t b = 0; b < calibration.size(); ++b) {
    calibration[b].low = static_cast<double>(b) / bins;
    calibration[b].high = static_cast<double>(b + 1) / bins;
  }
  for (const MissionRecord& r : records) {
    for (const StepRecord& step : r.step_records) {
      const double p = step.best_fit_probability;
      if (step.best_true_error < 0.0 || !(p >= 0.0 && p <= 1.0)) continue;  // truth unknown
      const auto b = std::min(static_cast<std::size_t>(p * bins), calibration.size() - 1);
      ++calibration[b].steps;
      calibration[b].truly_fit += step.best_true_error < tolerance ? 1 : 0;
      calibration[b].mean_fit_probability += p;  // a sum until the division below
    }
  }
  for (FitCalibrationBin& bin : calibration)
    bin.mean_fit_probability = bin.steps > 0 ? bin.mean_fit_probability / bin.steps : kNaN;
  return calibration;
}

}  // namespace tactex::evaluation
