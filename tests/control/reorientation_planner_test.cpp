#include "tactex/control/reorientation_planner.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <string>

#include "control/planning_support.hpp"
#include "tactex/geometry/so3.hpp"

namespace tactex::control {
namespace {

using testing::planOrThrow;

constexpr double kDeg = M_PI / 180.0;

Eigen::Quaterniond randomOrientation(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  return q.normalized();
}

// Replays the plan through the robot's own forward map with small steps, as a grasper would
// execute it: pitch set between intervals (pressed, object still), then roll and wrist rates.
Eigen::Matrix3d replayWithForwardMap(const robot::GripperModel& model,
                                     const ReorientationPlan& plan,
                                     const Eigen::Quaterniond& start) {
  robot::JointVector joints = robot::JointVector::Zero();
  joints[robot::kWrist] = plan.initial_wrist;
  Eigen::Matrix3d in_flange = start.toRotationMatrix();
  constexpr int kSubsteps = 50;
  for (int k = 0; k < plan.intervalCount(); ++k) {
    joints[robot::kLeftPitch] = joints[robot::kRightPitch] = plan.pitch[k];
    const robot::JointRates rates = plan.rates(k);
    const double dt = plan.interval / kSubsteps;
    for (int step = 0; step < kSubsteps; ++step) {
      const Eigen::Vector3d in_hand =
          model.objectAngularVelocity(joints, rates, plan.half_separation, true);
      // Constant rates: the midpoint wrist angle makes this step exact to second order.
      const Eigen::Matrix3d flange_from_hand =
          geometry::rotationAboutZ(joints[robot::kWrist] + 0.5 * rates.wrist * dt);
      in_flange = geometry::expMap<double>(flange_from_hand * in_hand * dt) * in_flange;
      joints[robot::kWrist] += rates.wrist * dt;
    }
  }
  return in_flange;
}

void expectWithinLimits(const robot::GripperModel& model, const ReorientationPlan& plan,
                        double max_duration) {
  const robot::JointLimits& limits = model.limits;
  for (int k = 0; k < plan.intervalCount(); ++k) {
    const robot::JointRates rates = plan.rates(k);
    EXPECT_LE(std::abs(rates.roll[0]), limits.roll_rate_max + 1e-12);
    EXPECT_LE(std::abs(rates.roll[1]), limits.roll_rate_max + 1e-12);
    EXPECT_LE(std::abs(rates.wrist), limits.wrist_rate_max + 1e-12);
    EXPECT_EQ(rates.pitch[0], 0.0);
    EXPECT_GE(plan.pitch[k], limits.pitch_min - 1e-12);
    EXPECT_LE(plan.pitch[k], limits.pitch_max + 1e-12);
  }
  EXPECT_GT(plan.interval, 0.0);
  EXPECT_LE(plan.motionDuration(), max_duration + 1e-9);
}

// 50 seeded random pairs, split in two cases to keep each one short.
void planRandomPairs(std::uint64_t seed, int count) {
  const robot::GripperModel model;
  const TrajectoryOptions options;
  const ReorientationPlanner planner(model, options);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pitch(-1.2, 1.2);
  std::uniform_real_distribution<double> wrist(-3.0, 3.0);
  std::uniform_real_distribution<double> separation(0.01, 0.025);
  std::vector<int> iterations;
  for (int trial = 0; trial < count; ++trial) {
    ReorientationRequest request;
    request.start = randomOrientation(rng);
    request.target = randomOrientation(rng);
    request.joints[robot::kLeftPitch] = request.joints[robot::kRightPitch] = pitch(rng);
    request.joints[robot::kWrist] = wrist(rng);
    request.half_separation = separation(rng);
    const ReorientationPlan plan = planOrThrow(planner, request);
    EXPECT_EQ(plan.solver_status.rfind("Solve", 0), 0u) << plan.solver_status;
    iterations.push_back(plan.iterations);
    const Eigen::Matrix3d reached = replayWithForwardMap(model, plan, request.start);
    EXPECT_LT(geometry::angularDistance(reached, request.target.toRotationMatrix()), 1.0 * kDeg)
        << "trial " << trial;
    EXPECT_LT(plan.terminal_error, options.terminal_tolerance);
    expectWithinLimits(model, plan, options.max_duration);
    // The knot orientations are the plan's own claim; the replay checks them.
    EXPECT_LT(geometry::angularDistance(plan.object_in_flange.back().toRotationMatrix(),
                                        request.target.toRotationMatrix()),
              1e-5);
  }
  std::sort(iterations.begin(), iterations.end());
  ::testing::Test::RecordProperty("median_iterations", iterations[iterations.size() / 2]);
}

TEST(ReorientationPlanner, RandomPairsReachTheirTargetsWithinLimitsFirstHalf) {
  planRandomPairs(20261214, 25);
}

TEST(ReorientationPlanner, RandomPairsReachTheirTargetsWithinLimitsSecondHalf) {
  planRandomPairs(977, 25);
}

TEST(ReorientationPlanner, PlansAreTimeEfficientAndPressSparingly) {
  const robot::GripperModel model;
  const ReorientationPlanner planner(model);
  ReorientationRequest request;
  request.start = Eigen::Quaterniond::Identity();
  // A pure rolling turn about the current roller axis: no pitch change is needed.
  request.target = Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY()));
  request.half_separation = 0.02;
  const ReorientationPlan plan = planOrThrow(planner, request);
  EXPECT_TRUE(plan.pitchChanges().empty());
  // Time-optimal: rolling at the rate limit, object speed (r / 2d) * 2 * roll_max.
  const double fastest =
      1.0 / (model.roller_radius / (2 * 0.02) * 2.0 * model.limits.roll_rate_max * 0.95);
  EXPECT_NEAR(plan.motionDuration(), fastest, 0.05 * fastest);
}

// A random target needs a pitch change (without one, rolling about the current axis and the
// wrist reach only a two-parameter family of orientations), and one or two presses reach any
// target. Every planned change is a real press: more than the tolerance the executor presses
// for, never a small free drag.
TEST(ReorientationPlanner, PitchChangesAreFewAndEachIsAPress) {
  const robot::GripperModel model;
  const TrajectoryOptions options;
  const ReorientationPlanner planner(model, options);
  std::mt19937_64 rng(404);
  std::uniform_real_distribution<double> pitch(-1.2, 1.2);
  std::uniform_real_distribution<double> separation(0.01, 0.025);
  int one_press = 0;
  constexpr int kTrials = 20;
  for (int trial = 0; trial < kTrials; ++trial) {
    ReorientationRequest request;
    request.start = randomOrientation(rng);
    request.target = randomOrientation(rng);
    request.joints[robot::kLeftPitch] = request.joints[robot::kRightPitch] = pitch(rng);
    request.half_separation = separation(rng);
    const ReorientationPlan plan = planOrThrow(planner, request);
    int changes = 0;
    double previous = plan.initial_pitch;
    for (int k = 0; k < plan.intervalCount(); ++k) {
      const double change = std::abs(plan.pitch[k] - previous);
      EXPECT_TRUE(change == 0.0 || change > ReorientationPlan::kPressTolerance)
          << "trial " << trial << " interval " << k << " changes the pitch by " << change;
      changes += change > 0.0 ? 1 : 0;
      previous = plan.pitch[k];
    }
    EXPECT_EQ(static_cast<int>(plan.pitchChanges().size()), changes) << "trial " << trial;
    EXPECT_GE(changes, 1) << "trial " << trial;
    EXPECT_LE(changes, options.presses.max_presses) << "trial " << trial;
    one_press += changes == 1 ? 1 : 0;
    EXPECT_LT(geometry::angularDistance(replayWithForwardMap(model, plan, request.start),
                                        request.target.toRotationMatrix()),
              1.0 * kDeg)
        << "trial " << trial;
  }
  std::cout << one_press << " of " << kTrials << " random targets planned with one press\n";
}

// 1 degree about the grasp axis x needs a press to remove exactly; allowed to stop 2 degrees
// short, a plan without a press does (it need not move at all: the start is within reach).
TEST(ReorientationPlanner, AToleranceLetsAPressFreePlanStopShort) {
  const robot::GripperModel model;
  const ReorientationPlanner planner(model);
  ReorientationRequest request;
  request.target = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()));
  request.start = Eigen::Quaterniond(Eigen::AngleAxisd(1.0 * kDeg, Eigen::Vector3d::UnitX())) *
                  Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()));
  const ReorientationPlan exact = planOrThrow(planner, request);
  EXPECT_EQ(exact.pitchChanges().size(), 1u);
  EXPECT_LT(exact.terminal_error, planner.options().terminal_tolerance);
  request.tolerance = 2.0 * kDeg;
  const ReorientationPlan short_of = planOrThrow(planner, request);
  EXPECT_TRUE(short_of.pitchChanges().empty());
  EXPECT_LE(short_of.terminal_error, request.tolerance + planner.options().terminal_tolerance);
  // It still rolls the 0.5 rad the target asks for about y.
  EXPECT_LT(geometry::angularDistance(replayWithForwardMap(model, short_of, request.start),
                                      request.target.toRotationMatrix()),
            request.tolerance + 1e-6);
}

TEST(ReorientationPlanner, WithoutPressesAllowedATargetOffTheRollingFamilyIsUnreachable) {
  TrajectoryOptions options;
  options.presses.max_presses = 0;
  const ReorientationPlanner planner(robot::GripperModel{}, options);
  ReorientationRequest request;
  request.target = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()));
  const ReorientationPlanOutcome outcome = planner.plan(request);
  std::cout << outcome.reason << "\n";
  EXPECT_EQ(outcome.result, ReorientationPlanResult::kUnreachable) << outcome.reason;
  EXPECT_FALSE(outcome.plan.has_value());
  request.tolerance = -0.1;
  EXPECT_THROW((void)planner.plan(request), std::invalid_argument);
}

TEST(ReorientationPlanner, WarmStartReplansFromADriftedStart) {
  const robot::GripperModel model;
  const ReorientationPlanner planner(model);
  ReorientationRequest request;
  request.start = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 0, 1).normalized()));
  request.target =
      Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 1, 0).normalized()));
  const ReorientationPlan first = planOrThrow(planner, request);
  ReorientationRequest drifted = request;
  drifted.start =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX())) * request.start;
  const ReorientationPlan replanned = planOrThrow(planner, drifted, &first);
  EXPECT_LT(geometry::angularDistance(replayWithForwardMap(model, replanned, drifted.start),
                                      drifted.target.toRotationMatrix()),
            1.0 * kDeg);
  ReorientationPlan wrong_size = first;
  wrong_size.pitch.pop_back();
  EXPECT_THROW((void)planner.plan(drifted, &wrong_size), std::invalid_argument);
}

TEST(ReorientationPlanner, UnreachableTargetWithinLimitsIsAFailureWithAReason) {
  robot::GripperModel model;
  // Rollers that can hardly pitch roll about y only; with the wrist about z the object can
  // never turn y onto z.
  model.limits.pitch_min = -0.01;
  model.limits.pitch_max = 0.01;
  const ReorientationPlanner planner(model);
  ReorientationRequest request;
  request.target = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  const ReorientationPlanOutcome outcome = planner.plan(request);
  std::cout << outcome.reason << "\n";
  EXPECT_EQ(outcome.result, ReorientationPlanResult::kUnreachable) << outcome.reason;
  EXPECT_FALSE(outcome.plan.has_value());
  EXPECT_NE(outcome.reason.find("not reachable"), std::string::npos) << outcome.reason;
  EXPECT_FALSE(outcome.solver_status.empty());
  EXPECT_GT(outcome.terminal_error, planner.options().terminal_tolerance);
}

TEST(ReorientationPlanner, TooShortAHorizonIsAFailureWithAReason) {
  TrajectoryOptions options;
  options.max_duration = 0.1;  // a half turn needs about 0.5 s at the rate limits
  const ReorientationPlanner planner(robot::GripperModel{}, options);
  ReorientationRequest request;
  request.target = Eigen::Quaterniond(Eigen::AngleAxisd(3.0, Eigen::Vector3d::UnitY()));
  const ReorientationPlanOutcome outcome = planner.plan(request);
  std::cout << outcome.reason << "\n";
  EXPECT_EQ(outcome.result, ReorientationPlanResult::kUnreachable) << outcome.reason;
  EXPECT_FALSE(outcome.plan.has_value());
  EXPECT_NE(outcome.reason.find(outcome.solver_status), std::string::npos) << outcome.reason;
  EXPECT_NE(outcome.reason.find("0.1 s"), std::string::npos) << outcome.reason;
}

TEST(ReorientationPlanner, AnIterationLimitTooLowIsAFailureWithAReason) {
  TrajectoryOptions options;
  options.max_iterations = 1;
  const ReorientationPlanner planner(robot::GripperModel{}, options);
  ReorientationRequest request;
  request.target =
      Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 1, 0).normalized()));
  const ReorientationPlanOutcome outcome = planner.plan(request);
  std::cout << outcome.reason << "\n";
  EXPECT_EQ(outcome.result, ReorientationPlanResult::kNotConverged) << outcome.reason;
  EXPECT_FALSE(outcome.plan.has_value());
  EXPECT_EQ(outcome.solver_status, "Maximum_Iterations_Exceeded");
  EXPECT_NE(outcome.reason.find("after 1 iterations"), std::string::npos) << outcome.reason;
}

// Ipopt reads ipopt.opt from the working directory unless told not to; the planner's settings
// must not depend on where it runs. One iteration could not reach this target.
TEST(ReorientationPlanner, IgnoresAnIpoptOptionsFileInTheWorkingDirectory) {
  const std::filesystem::path previous = std::filesystem::current_path();
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("tactex_ipopt_opt_" + std::to_string(::getpid()));
  std::filesystem::create_directories(scratch);
  std::ofstream(scratch / "ipopt.opt") << "max_iter 1\n";
  std::filesystem::current_path(scratch);
  const ReorientationPlanner planner(robot::GripperModel{});
  ReorientationRequest request;
  request.target =
      Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 1, 0).normalized()));
  ReorientationPlan plan;
  EXPECT_NO_THROW(plan = planOrThrow(planner, request));
  std::filesystem::current_path(previous);
  std::filesystem::remove_all(scratch);
  EXPECT_GT(plan.iterations, 1);
  EXPECT_LT(plan.terminal_error, planner.options().terminal_tolerance);
}

TEST(ReorientationPlanner, RejectsBadRequests) {
  const ReorientationPlanner planner(robot::GripperModel{});
  ReorientationRequest request;
  request.half_separation = 0.0;
  EXPECT_THROW((void)planner.plan(request), std::invalid_argument);
  request.half_separation = 0.02;
  request.target.coeffs().setConstant(NAN);
  EXPECT_THROW((void)planner.plan(request), std::invalid_argument);
  TrajectoryOptions options;
  options.intervals = 0;
  EXPECT_THROW(ReorientationPlanner(robot::GripperModel{}, options), std::invalid_argument);
}

}  // namespace
}  // namespace tactex::control
