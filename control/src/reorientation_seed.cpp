#include "reorientation_seed.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "tactex/geometry/so3.hpp"
#include "tactex/robot/gripper_model.hpp"

namespace tactex::control::detail {
namespace {

double wrapAngle(double angle) {
  return std::remainder(angle, 2.0 * M_PI);
}

// The turn beta about unit `axis` that brings Exp(beta axis) closest to r, and the angle left.
// tr(Exp(beta a)^T r) = a^T r a + cos(beta) (tr r - a^T r a) + sin(beta) a . v with
// v = vee(r - r^T), largest at beta = atan2(a . v, tr r - a^T r a).
struct AxisFit {
  double turn = 0.0;
  double residual = 0.0;
};
AxisFit fitTurnAbout(const Eigen::Vector3d& axis, const Eigen::Matrix3d& r) {
  const Eigen::Vector3d v(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
  const double along = axis.dot(r * axis);
  const double cosine_part = r.trace() - along;
  const double sine_part = axis.dot(v);
  AxisFit fit;
  fit.turn = std::atan2(sine_part, cosine_part);
  const double trace = along + std::hypot(cosine_part, sine_part);
  fit.residual = std::acos(std::clamp(0.5 * (trace - 1.0), -1.0, 1.0));
  return fit;
}

// Closest reach without a press for a wrist turn: the residual after the best turn about a(p0).
AxisFit fitWithWrist(const ShootingProblem& problem, const Eigen::Matrix3d& q, double wrist_turn) {
  const Eigen::Matrix3d r = geometry::rotationAboutZ(-(problem.initial_wrist + wrist_turn)) * q;
  return fitTurnAbout(robot::GripperModel::rollerAxis(problem.initial_pitch), r);
}

double rollSpeed(const ShootingProblem& problem) {
  return std::abs(problem.rolling_gain) * problem.roll_sum_max;
}

double seedCost(const ShootingProblem& problem, const StructureSeed& seed) {
  double rolling = 0.0;
  for (double turn : seed.turn)
    rolling += std::abs(turn) / rollSpeed(problem);
  double pitching = 0.0;
  for (std::size_t s = 1; s < seed.pitch.size(); ++s)
    pitching += std::abs(seed.pitch[s] - seed.pitch[s - 1]);
  return std::max(rolling, std::abs(seed.wrist_turn) / problem.wrist_rate_max) +
         pitching / problem.pitch_rate_max;
}

// One roller axis and the wrist reach q exactly when Rz(-wrist_N) q turns about an axis with
// no grasp-axis part, which fixes wrist_N up to two roots; each root gives the axis (pitch)
// and the turn. Appends the roots whose pitch is within the limits and at least
// min_press_change from `previous_pitch`.
struct SingleAxis {
  double pitch = 0.0;
  double turn = 0.0;
  double wrist_turn = 0.0;
};
void singleAxisRoots(const ShootingProblem& problem, const Eigen::Matrix3d& q,
                     double previous_pitch, std::vector<SingleAxis>& roots) {
  // m = Rz(-w0) q: Rz(-t) m = Exp(beta a(p)) with t the wrist turn.
  const Eigen::Matrix3d m = geometry::rotationAboutZ(-problem.initial_wrist) * q;
  // The axis of Rz(-t) m has no x part when (Rz(-t) m)(2,1) = (Rz(-t) m)(1,2), i.e.
  // m(2,1) = -sin(t) m(0,2) + cos(t) m(1,2).
  const double a = m(1, 2);
  const double b = -m(0, 2);
  const double c = m(2, 1);
  const double rho = std::hypot(a, b);
  std::vector<double> wrist_turns;
  if (rho > 1e-9) {
    if (std::abs(c) > rho) return;
    const double centre = std::atan2(b, a);
    const double spread = std::acos(std::clamp(c / rho, -1.0, 1.0));
    wrist_turns = {centre + spread, centre - spread};
  } else {
    for (int i = 0; i < 8; ++i)  // m keeps z (up to sign): sample the free wrist angle
      wrist_turns.push_back(2.0 * M_PI * i / 8.0);
  }
  for (double candidate : wrist_turns) {
    SingleAxis root;
    root.wrist_turn = wrapAngle(candidate);
    const Eigen::Vector3d rotation =
        geometry::logMap<double>(Eigen::Matrix3d(geometry::rotationAboutZ(-root.wrist_turn) * m));
    double turn = rotation.norm();
    if (turn < 1e-9) continue;  // no turn: not a press structure
    Eigen::Vector3d axis = rotation / turn;
    if (std::abs(axis.x()) > 1e-6) continue;  // not a root after all (clamped acos)
    if (axis.y() < 0.0) {
      axis = -axis;
      turn = -turn;
    }
    double pitch = std::atan2(axis.z(), axis.y());  // in [-pi/2, pi/2]
    if (pitch > problem.pitch_max + 1e-9) {
      pitch -= M_PI;
      turn = -turn;
    }
    if (pitch < problem.pitch_min - 1e-9 || pitch > problem.pitch_max + 1e-9) continue;
    if (std::abs(pitch - previous_pitch) < problem.min_press_change) continue;
    root.pitch = pitch;
    root.turn = turn;
    roots.push_back(root);
  }
}

// Grid of the turns tried for a segment before the closed-form last one.
std::array<double, 12> turnGrid() {
  std::array<double, 12> grid{};
  for (int i = 0; i < 12; ++i)
    grid[static_cast<std::size_t>(i)] = -M_PI + (i + 1) * M_PI / 6.0;  // -150 ... 180 deg
  return grid;
}

}  // namespace

StructureSeed seedWithoutPress(const ShootingProblem& problem,
                               const Eigen::Matrix3d& start_in_hand) {
  const Eigen::Matrix3d q = problem.target * start_in_hand.transpose();
  // The residual is smooth in the wrist turn: a grid, then golden-section refinement about
  // the best grid point.
  constexpr int kGrid = 72;
  double best_turn = 0.0;
  double best_residual = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kGrid; ++i) {
    const double wrist = -M_PI + 2.0 * M_PI * i / kGrid;
    const double residual = fitWithWrist(problem, q, wrist).residual;
    if (residual < best_residual) {
      best_residual = residual;
      best_turn = wrist;
    }
  }
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  double low = best_turn - 2.0 * M_PI / kGrid;
  double high = best_turn + 2.0 * M_PI / kGrid;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double left = high - golden * (high - low);
    const double right = low + golden * (high - low);
    if (fitWithWrist(problem, q, left).residual < fitWithWrist(problem, q, right).residual) {
      high = right;
    } else {
      low = left;
    }
  }
  StructureSeed seed;
  seed.wrist_turn = wrapAngle(0.5 * (low + high));
  const AxisFit fit = fitWithWrist(problem, q, seed.wrist_turn);
  seed.pitch = {problem.initial_pitch};
  seed.turn = {fit.turn};
  seed.error = fit.residual;
  seed.cost = seedCost(problem, seed);
  return seed;
}

std::optional<StructureSeed> seedWithPresses(const ShootingProblem& problem,
                                             const Eigen::Matrix3d& start_in_hand, int presses) {
  const Eigen::Vector3d first_axis = robot::GripperModel::rollerAxis(problem.initial_pitch);
  const std::array<double, 12> turns = turnGrid();
  std::vector<double> middle_pitches;
  if (presses == 2) {
    for (int i = 0; i <= 8; ++i)
      middle_pitches.push_back(problem.pitch_min +
                               (problem.pitch_max - problem.pitch_min) * (0.05 + 0.9 * i / 8.0));
  } else {
    middle_pitches.push_back(problem.initial_pitch);  // unused: one press
  }
  std::optional<StructureSeed> best;
  std::vector<SingleAxis> roots;
  for (double first_turn : turns) {
    const Eigen::Matrix3d after_first = geometry::expMap<double>(first_turn * first_axis);
    for (double middle_pitch : middle_pitches) {
      if (presses == 2 && std::abs(middle_pitch - problem.initial_pitch) < problem.min_press_change)
        continue;
      for (double middle_turn : turns) {
        Eigen::Matrix3d before_last = after_first;
        if (presses == 2) {
          before_last = geometry::expMap<double>(middle_turn *
                                                 robot::GripperModel::rollerAxis(middle_pitch)) *
                        after_first;
        }
        const Eigen::Matrix3d q = problem.target * (before_last * start_in_hand).transpose();
        roots.clear();
        singleAxisRoots(problem, q, presses == 2 ? middle_pitch : problem.initial_pitch, roots);
        for (const SingleAxis& root : roots) {
          StructureSeed seed;
          seed.pitch = {problem.initial_pitch};
          seed.turn = {first_turn};
          if (presses == 2) {
            seed.pitch.push_back(middle_pitch);
            seed.turn.push_back(middle_turn);
          }
          seed.pitch.push_back(root.pitch);
          seed.turn.push_back(root.turn);
          seed.wrist_turn = root.wrist_turn;
          seed.cost = seedCost(problem, seed);
          if (!best || seed.cost < best->cost) best = seed;
        }
        if (presses == 1) break;  // the middle turn is not used
      }
    }
  }
  return best;
}

std::vector<int> allocateIntervals(const ShootingProblem& problem, const StructureSeed& seed) {
  const int segments = static_cast<int>(seed.turn.size());
  const int n = problem.intervals;
  std::vector<double> share(seed.turn.size());
  double total = 0.0;
  for (std::size_t s = 0; s < seed.turn.size(); ++s) {
    // A segment the seed barely uses still gets room to roll a little.
    share[s] = std::abs(seed.turn[s]) + 0.05;
    total += share[s];
  }
  std::vector<int> counts(seed.turn.size(), 1);
  int left = n - segments;
  // Largest remainders: each segment gets floor(share * left), then the biggest fractions.
  std::vector<double> remainder(seed.turn.size());
  int given = 0;
  for (std::size_t s = 0; s < share.size(); ++s) {
    const double exact = share[s] / total * left;
    const int whole = static_cast<int>(std::floor(exact));
    counts[s] += whole;
    given += whole;
    remainder[s] = exact - whole;
  }
  std::vector<std::size_t> order(share.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&remainder](std::size_t a, std::size_t b) { return remainder[a] > remainder[b]; });
  for (int i = 0; i < left - given; ++i)
    ++counts[order[static_cast<std::size_t>(i) % order.size()]];
  return counts;
}

ShootingControls layOut(const ShootingProblem& problem, const StructureSeed& seed) {
  const std::vector<int> starts = problem.segmentStarts();
  const int n = problem.intervals;
  double interval = std::abs(seed.wrist_turn) / (problem.wrist_rate_max * n);
  for (int s = 0; s < problem.segments; ++s) {
    const int count = starts[static_cast<std::size_t>(s) + 1] - starts[static_cast<std::size_t>(s)];
    interval = std::max(
        interval, std::abs(seed.turn[static_cast<std::size_t>(s)]) / (rollSpeed(problem) * count));
  }
  ShootingControls controls;
  controls.interval = std::clamp(1.02 * interval, problem.interval_min, problem.interval_max);
  for (int s = 0; s < problem.segments; ++s) {
    const int begin = starts[static_cast<std::size_t>(s)];
    const int end = starts[static_cast<std::size_t>(s) + 1];
    // The object turns rolling_gain rad per roll-sum rad.
    const double roll_sum = seed.turn[static_cast<std::size_t>(s)] /
                            (problem.rolling_gain * (end - begin) * controls.interval);
    for (int k = begin; k < end; ++k) {
      controls.pitch.push_back(seed.pitch[static_cast<std::size_t>(s)]);
      controls.roll_sum.push_back(
          std::clamp(roll_sum, -problem.roll_sum_max, problem.roll_sum_max));
    }
  }
  controls.wrist_rate.assign(static_cast<std::size_t>(n),
                             std::clamp(seed.wrist_turn / (n * controls.interval),
                                        -problem.wrist_rate_max, problem.wrist_rate_max));
  return controls;
}

}  // namespace tactex::control::detail
