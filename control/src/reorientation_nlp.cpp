#include "reorientation_nlp.hpp"

#include <IpIpoptData.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <unsupported/Eigen/AutoDiff>

#include "tactex/geometry/so3.hpp"
#include "tactex/robot/gripper_model.hpp"

namespace tactex::control::detail {
namespace {

using Defect9 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 9, 1>>;
using Terminal4 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 4, 1>>;
using Small3 = Eigen::AutoDiffScalar<Eigen::Vector3d>;

template <typename Scalar>
using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
template <typename Scalar>
using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;

// Rotation defect of interval k and its exact Jacobian in the nine local variables
// (phi_k, phi_{k+1}, pitch, roll sum, h). The defect is zero when the chart states at both
// knots are joined by rolling at `pitch` with `roll_sum` for h seconds:
//   D = Log(E),  E = (Exp(phi_{k+1}) Rref_{k+1})^T Exp(u) Exp(phi_k) Rref_k,
//   u = h * gain * roll_sum * a(pitch).
// Perturbing a factor on the right, E * Exp(delta), moves D by Jr^-1(D) * delta, and each
// factor's perturbation is carried to the right end of E by the adjoint of what follows it.
template <typename Scalar>
void rollingDefect(const ShootingProblem& problem, int k, const Scalar* local, Vector3<Scalar>& d,
                   Eigen::Matrix<Scalar, 3, 9>* jacobian) {
  using std::cos;
  using std::sin;
  const Vector3<Scalar> phi_k(local[0], local[1], local[2]);
  const Vector3<Scalar> phi_next(local[3], local[4], local[5]);
  const Scalar& pitch = local[6];
  const Scalar& roll_sum = local[7];
  const Scalar& h = local[8];
  const double gain = problem.rolling_gain;
  const Vector3<Scalar> axis(Scalar(0), cos(pitch), sin(pitch));
  const Scalar turn = (h * roll_sum) * gain;
  const Vector3<Scalar> u = turn * axis;
  // The references are constants: mixed products keep them out of the derivative arithmetic
  // when Scalar is an automatic-differentiation type.
  const Eigen::Matrix3d& reference_k = problem.reference[k];
  const Eigen::Matrix3d& reference_next = problem.reference[k + 1];
  const Matrix3<Scalar> before = geometry::expMap<Scalar>(phi_k) * reference_k;
  const Matrix3<Scalar> after = geometry::expMap<Scalar>(phi_next) * reference_next;
  const Matrix3<Scalar> e = after.transpose() * geometry::expMap<Scalar>(u) * before;
  d = geometry::logMap<Scalar>(e);
  if (jacobian == nullptr) return;
  const Matrix3<Scalar> log_inverse = geometry::rightJacobianInverse<Scalar>(d);
  jacobian->template block<3, 3>(0, 0) =
      (log_inverse * reference_k.transpose()) * geometry::rightJacobian<Scalar>(phi_k);
  jacobian->template block<3, 3>(0, 3) =
      -((log_inverse * e.transpose()) * reference_next.transpose()) *
      geometry::rightJacobian<Scalar>(phi_next);
  const Matrix3<Scalar> d_u =
      (log_inverse * before.transpose()) * geometry::rightJacobian<Scalar>(u);
  const Vector3<Scalar> axis_slope(Scalar(0), -sin(pitch), cos(pitch));
  jacobian->col(6) = d_u * (turn * axis_slope);
  jacobian->col(7) = d_u * ((h * gain) * axis);
  jacobian->col(8) = d_u * ((roll_sum * gain) * axis);
}

// A 3 x 3 matrix function of one 3-vector v, differentiated with three-variable automatic
// differentiation and carried to the nine local variables by the chain rule through dv/dx.
// Each factor of the defect Jacobian depends on one such vector, so this is exact and far
// cheaper than differentiating the whole chain in nine variables.
template <typename Function>
Matrix3<Defect9> liftToLocal(const Eigen::Vector3d& v, const Eigen::Matrix<double, 3, 9>& dv_dx,
                             Function function) {
  Vector3<Small3> v_small;
  for (int i = 0; i < 3; ++i)
    v_small[i] = Small3(v[i], 3, i);
  const Matrix3<Small3> value = function(v_small);
  Matrix3<Defect9> lifted;
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) {
      lifted(r, c) = Defect9(value(r, c).value(), dv_dx.transpose() * value(r, c).derivatives());
    }
  }
  return lifted;
}

// sum_r lambda_r * d^2 D_r / (dx_i dx_j) for interval k's rotation defect (as the (j, i)
// entry; the caller symmetrises). The analytic Jacobian of rollingDefect is differentiated
// once more: its factors Jr^-1(D), Jr(phi_k), Jr(phi_{k+1}), Jr(u) and B = Exp(phi_k) Rref_k
// each depend on one 3-vector whose derivative in the local variables is known, E moves by
// E * hat(Jr(D) * J * dx), and the control-dependent columns are differentiated directly.
void rollingDefectCurvature(const ShootingProblem& problem, int k, const double* local,
                            const double* multipliers, Eigen::Matrix<double, 9, 9>& curvature) {
  Eigen::Vector3d d;
  Eigen::Matrix<double, 3, 9> jacobian;
  rollingDefect<double>(problem, k, local, d, &jacobian);
  const Eigen::Vector3d phi_k(local[0], local[1], local[2]);
  const Eigen::Vector3d phi_next(local[3], local[4], local[5]);
  const double pitch = local[6], roll_sum = local[7], h = local[8];
  const double gain = problem.rolling_gain;
  const Eigen::Matrix3d& reference_k = problem.reference[k];
  const Eigen::Matrix3d& reference_next = problem.reference[k + 1];
  const Eigen::Vector3d axis(0.0, std::cos(pitch), std::sin(pitch));
  const Eigen::Vector3d axis_slope(0.0, -std::sin(pitch), std::cos(pitch));
  const double turn = gain * h * roll_sum;
  const Eigen::Vector3d u = turn * axis;
  const Eigen::Matrix3d e = (geometry::expMap<double>(phi_next) * reference_next).transpose() *
                            geometry::expMap<double>(u) * geometry::expMap<double>(phi_k) *
                            reference_k;

  Eigen::Matrix<double, 3, 9> select_k = Eigen::Matrix<double, 3, 9>::Zero();
  select_k.leftCols<3>().setIdentity();
  Eigen::Matrix<double, 3, 9> select_next = Eigen::Matrix<double, 3, 9>::Zero();
  select_next.middleCols<3>(3).setIdentity();
  Eigen::Matrix<double, 3, 9> du_dx = Eigen::Matrix<double, 3, 9>::Zero();
  du_dx.col(6) = turn * axis_slope;
  du_dx.col(7) = (gain * h) * axis;
  du_dx.col(8) = (gain * roll_sum) * axis;

  const Matrix3<Defect9> log_inverse = liftToLocal(
      d, jacobian, [](const Vector3<Small3>& v) { return geometry::rightJacobianInverse(v); });
  const Matrix3<Defect9> jr_k = liftToLocal(
      phi_k, select_k, [](const Vector3<Small3>& v) { return geometry::rightJacobian(v); });
  const Matrix3<Defect9> jr_next = liftToLocal(
      phi_next, select_next, [](const Vector3<Small3>& v) { return geometry::rightJacobian(v); });
  const Matrix3<Defect9> jr_u =
      liftToLocal(u, du_dx, [](const Vector3<Small3>& v) { return geometry::rightJacobian(v); });
  const Matrix3<Defect9> before_transposed =
      liftToLocal(phi_k, select_k, [&reference_k](const Vector3<Small3>& v) {
        return Matrix3<Small3>((geometry::expMap(v) * reference_k).transpose());
      });
  // E * Exp(delta): delta = Jr(D) * J * dx, so dE/dx_j = E * hat(delta_j).
  const Eigen::Matrix<double, 3, 9> delta = geometry::rightJacobian<double>(d) * jacobian;
  Matrix3<Defect9> e_transposed;
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r)
      e_transposed(r, c) = Defect9(e(c, r), Eigen::Matrix<double, 9, 1>::Zero());
  }
  for (int j = 0; j < 9; ++j) {
    const Eigen::Matrix3d slope = e * geometry::skew(delta.col(j));
    for (int c = 0; c < 3; ++c) {
      for (int r = 0; r < 3; ++r)
        e_transposed(r, c).derivatives()[j] = slope(c, r);
    }
  }

  Eigen::Matrix<Defect9, 3, 9> second;
  second.leftCols<3>() = (log_inverse * reference_k.transpose()) * jr_k;
  second.middleCols<3>(3) = -((log_inverse * e_transposed) * reference_next.transpose()) * jr_next;
  const Matrix3<Defect9> d_u = (log_inverse * before_transposed) * jr_u;
  const Defect9 pitch_ad(pitch, 9, 6), roll_ad(roll_sum, 9, 7), h_ad(h, 9, 8);
  const Vector3<Defect9> axis_ad(Defect9(0.0, Eigen::Matrix<double, 9, 1>::Zero()), cos(pitch_ad),
                                 sin(pitch_ad));
  const Vector3<Defect9> slope_ad(Defect9(0.0, Eigen::Matrix<double, 9, 1>::Zero()), -sin(pitch_ad),
                                  cos(pitch_ad));
  second.col(6) = d_u * (((h_ad * roll_ad) * gain) * slope_ad);
  second.col(7) = d_u * ((h_ad * gain) * axis_ad);
  second.col(8) = d_u * ((roll_ad * gain) * axis_ad);
  for (int i = 0; i < 9; ++i) {
    curvature.col(i) = multipliers[0] * second(0, i).derivatives() +
                       multipliers[1] * second(1, i).derivatives() +
                       multipliers[2] * second(2, i).derivatives();
  }
}

// Terminal error Log(target^T Rz(wrist_N) Exp(phi_N) Rref_N) and its Jacobian in
// (phi_N, wrist_N).
template <typename Scalar>
void terminalError(const ShootingProblem& problem, const Scalar* local, Vector3<Scalar>& t,
                   Eigen::Matrix<Scalar, 3, 4>* jacobian) {
  using std::cos;
  using std::sin;
  const Vector3<Scalar> phi(local[0], local[1], local[2]);
  const Scalar& wrist_angle = local[3];
  Matrix3<Scalar> wrist = Matrix3<Scalar>::Identity();
  wrist(0, 0) = cos(wrist_angle);
  wrist(0, 1) = -sin(wrist_angle);
  wrist(1, 0) = sin(wrist_angle);
  wrist(1, 1) = cos(wrist_angle);
  const Eigen::Matrix3d& reference = problem.reference[problem.intervals];
  const Matrix3<Scalar> in_hand = geometry::expMap<Scalar>(phi) * reference;
  t = geometry::logMap<Scalar>(Matrix3<Scalar>((problem.target.transpose() * wrist) * in_hand));
  if (jacobian == nullptr) return;
  const Matrix3<Scalar> log_inverse = geometry::rightJacobianInverse<Scalar>(t);
  jacobian->template block<3, 3>(0, 0) =
      (log_inverse * reference.transpose()) * geometry::rightJacobian<Scalar>(phi);
  jacobian->col(3) = (log_inverse * in_hand.transpose()).col(2);
}

double smoothAbs(double value, double smoothing) {
  return std::sqrt(value * value + smoothing * smoothing) - smoothing;
}

double smoothAbsSlope(double value, double smoothing) {
  return value / std::sqrt(value * value + smoothing * smoothing);
}

double smoothAbsCurvature(double value, double smoothing) {
  const double r2 = value * value + smoothing * smoothing;
  return smoothing * smoothing / (r2 * std::sqrt(r2));
}

// The nine local variables of interval k's rotation defect, in derivative order.
std::array<int, 9> defectColumns(const ShootingProblem& problem, int k) {
  const int a = problem.knotOffset(k);
  const int b = problem.knotOffset(k + 1);
  return {a,
          a + 1,
          a + 2,
          b,
          b + 1,
          b + 2,
          problem.pitchIndex(problem.segment_of[k]),
          problem.rollIndex(k),
          problem.intervalIndex()};
}

std::array<int, 4> terminalColumns(const ShootingProblem& problem) {
  const int last = problem.knotOffset(problem.intervals);
  return {last, last + 1, last + 2, problem.finalWristIndex()};
}

}  // namespace

std::vector<int> ShootingProblem::segmentStarts() const {
  std::vector<int> starts(static_cast<std::size_t>(segments) + 1, intervals);
  for (int k = intervals - 1; k >= 0; --k)
    starts[static_cast<std::size_t>(segment_of[k])] = k;
  return starts;
}

std::vector<Eigen::Matrix3d> integrateHandOrientations(const ShootingProblem& problem,
                                                       const Eigen::Matrix3d& start_in_hand,
                                                       const ShootingControls& controls) {
  std::vector<Eigen::Matrix3d> knots{start_in_hand};
  knots.reserve(controls.pitch.size() + 1);
  for (std::size_t k = 0; k < controls.pitch.size(); ++k) {
    const Eigen::Vector3d axis = robot::GripperModel::rollerAxis(controls.pitch[k]);
    const Eigen::Vector3d turn =
        controls.interval * controls.roll_sum[k] * problem.rolling_gain * axis;
    knots.emplace_back(geometry::expMap<double>(turn) * knots.back());
  }
  return knots;
}

ReorientationNlp::ReorientationNlp(const ShootingProblem& problem, const ShootingControls& guess)
    : problem_(problem), guess_(guess) {
  buildHessianStructure();
}

void ReorientationNlp::buildHessianStructure() {
  std::vector<std::pair<int, int>> entries;
  auto add = [&entries](int i, int j) { entries.emplace_back(std::max(i, j), std::min(i, j)); };
  const int h = problem_.intervalIndex();
  for (int k = 0; k < problem_.intervals; ++k) {
    const std::array<int, 9> columns = defectColumns(problem_, k);
    for (int i = 0; i < 9; ++i) {
      for (int j = 0; j <= i; ++j)
        add(columns[i], columns[j]);
    }
    add(problem_.wristRateIndex(k), problem_.wristRateIndex(k));
    add(problem_.wristRateIndex(k), h);
  }
  for (int segment = 1; segment < problem_.segments; ++segment) {
    add(problem_.pitchIndex(segment), problem_.pitchIndex(segment - 1));
    add(problem_.pitchIndex(segment - 1), problem_.pitchIndex(segment - 1));
  }
  const std::array<int, 4> terminal = terminalColumns(problem_);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j <= i; ++j)
      add(terminal[i], terminal[j]);
  }
  std::sort(entries.begin(), entries.end());
  entries.erase(std::unique(entries.begin(), entries.end()), entries.end());
  hessian_entries_ = std::move(entries);

  // eval_h runs every iteration: look each value's slot up once here.
  defect_slots_.clear();
  interval_slots_.clear();
  for (int k = 0; k < problem_.intervals; ++k) {
    const std::array<int, 9> columns = defectColumns(problem_, k);
    for (int i = 0; i < 9; ++i) {
      for (int j = 0; j <= i; ++j)
        defect_slots_.push_back(hessianSlot(columns[i], columns[j]));
    }
    IntervalSlots slots;
    slots.roll_roll = hessianSlot(problem_.rollIndex(k), problem_.rollIndex(k));
    slots.roll_h = hessianSlot(problem_.rollIndex(k), h);
    slots.wrist_wrist = hessianSlot(problem_.wristRateIndex(k), problem_.wristRateIndex(k));
    slots.wrist_h = hessianSlot(problem_.wristRateIndex(k), h);
    interval_slots_.push_back(slots);
  }
  press_slots_.assign(static_cast<std::size_t>(problem_.segments), PressSlots{});
  for (int segment = 1; segment < problem_.segments; ++segment) {
    const int pitch = problem_.pitchIndex(segment);
    const int before = problem_.pitchIndex(segment - 1);
    PressSlots& slots = press_slots_[static_cast<std::size_t>(segment)];
    slots.pitch_pitch = hessianSlot(pitch, pitch);
    slots.previous_previous = hessianSlot(before, before);
    slots.pitch_previous = hessianSlot(pitch, before);
  }
  terminal_slots_.clear();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j <= i; ++j)
      terminal_slots_.push_back(hessianSlot(terminal[i], terminal[j]));
  }
}

int ReorientationNlp::hessianSlot(int row, int col) const {
  const std::pair<int, int> key(std::max(row, col), std::min(row, col));
  const auto found = std::lower_bound(hessian_entries_.begin(), hessian_entries_.end(), key);
  return static_cast<int>(found - hessian_entries_.begin());
}

bool ReorientationNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = problem_.variableCount();
  m = problem_.constraintCount();
  nnz_jac_g =
      problem_.intervals * 3 * 9 + (problem_.intervals + 2) + 3 * 4 + 2 * (problem_.segments - 1);
  nnz_h_lag = static_cast<Ipopt::Index>(hessian_entries_.size());
  index_style = C_STYLE;
  return true;
}

bool ReorientationNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                       Ipopt::Index m, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  // Chart coordinates stay well inside the log map's injectivity radius (|phi| < pi).
  constexpr double kChartBound = 1.8;
  constexpr double kFree = 2e19;
  for (int i = 0; i < n; ++i) {
    x_l[i] = -kFree;
    x_u[i] = kFree;
  }
  for (int k = 0; k <= problem_.intervals; ++k) {
    for (int i = 0; i < 3; ++i) {
      const bool fixed = k == 0;  // the start is known
      x_l[problem_.knotOffset(k) + i] = fixed ? 0.0 : -kChartBound;
      x_u[problem_.knotOffset(k) + i] = fixed ? 0.0 : kChartBound;
    }
  }
  for (int k = 0; k < problem_.intervals; ++k) {
    x_l[problem_.rollIndex(k)] = -problem_.roll_sum_max;
    x_u[problem_.rollIndex(k)] = problem_.roll_sum_max;
    x_l[problem_.wristRateIndex(k)] = -problem_.wrist_rate_max;
    x_u[problem_.wristRateIndex(k)] = problem_.wrist_rate_max;
  }
  // Segment 0 is at the pitch the rollers have; the others anywhere within the limits.
  x_l[problem_.pitchIndex(0)] = x_u[problem_.pitchIndex(0)] = problem_.initial_pitch;
  for (int segment = 1; segment < problem_.segments; ++segment) {
    x_l[problem_.pitchIndex(segment)] = problem_.pitch_min;
    x_u[problem_.pitchIndex(segment)] = problem_.pitch_max;
  }
  x_l[problem_.intervalIndex()] = problem_.interval_min;
  x_u[problem_.intervalIndex()] = problem_.interval_max;
  for (int j = 0; j < m; ++j)
    g_l[j] = g_u[j] = 0.0;
  for (int i = 0; i < 3; ++i) {
    g_l[problem_.terminalRow() + i] = -problem_.terminal_box;
    g_u[problem_.terminalRow() + i] = problem_.terminal_box;
  }
  for (int segment = 1; segment < problem_.segments; ++segment) {
    g_l[problem_.pressRow(segment)] = problem_.min_press_change;
    g_u[problem_.pressRow(segment)] = kFree;
  }
  return true;
}

bool ReorientationNlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool,
                                          Ipopt::Number*, Ipopt::Number*, Ipopt::Index, bool,
                                          Ipopt::Number*) {
  if (!init_x) return false;
  // The charts are centred on the guess's own trajectory, so every chart coordinate starts
  // at zero and every defect is satisfied; only the terminal error remains (if any).
  for (int i = 0; i < n; ++i)
    x[i] = 0.0;
  double wrist = problem_.initial_wrist;
  for (int k = 0; k < problem_.intervals; ++k) {
    wrist += guess_.interval * guess_.wrist_rate[k];
    x[problem_.rollIndex(k)] = guess_.roll_sum[k];
    x[problem_.wristRateIndex(k)] = guess_.wrist_rate[k];
  }
  const std::vector<int> starts = problem_.segmentStarts();
  for (int segment = 0; segment < problem_.segments; ++segment)
    x[problem_.pitchIndex(segment)] = guess_.pitch[starts[static_cast<std::size_t>(segment)]];
  x[problem_.finalWristIndex()] = wrist;
  x[problem_.intervalIndex()] = guess_.interval;
  return true;
}

bool ReorientationNlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool,
                              Ipopt::Number& obj_value) {
  const double h = x[problem_.intervalIndex()];
  double effort = 0.0;
  for (int k = 0; k < problem_.intervals; ++k) {
    const double roll = x[problem_.rollIndex(k)] / problem_.roll_sum_max;
    const double wrist = x[problem_.wristRateIndex(k)] / problem_.wrist_rate_max;
    effort += roll * roll + wrist * wrist;
  }
  double pitch_travel = 0.0;
  for (int segment = 1; segment < problem_.segments; ++segment) {
    pitch_travel += smoothAbs(x[problem_.pitchIndex(segment)] - x[problem_.pitchIndex(segment - 1)],
                              problem_.pitch_smoothing);
  }
  obj_value = problem_.time_weight * problem_.intervals * h + problem_.effort_weight * h * effort +
              (problem_.time_weight / problem_.pitch_rate_max + problem_.pitch_change_weight) *
                  pitch_travel;
  return true;
}

bool ReorientationNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool,
                                   Ipopt::Number* grad_f) {
  for (int i = 0; i < n; ++i)
    grad_f[i] = 0.0;
  const double h = x[problem_.intervalIndex()];
  const double pitch_weight =
      problem_.time_weight / problem_.pitch_rate_max + problem_.pitch_change_weight;
  const double roll_scale = 1.0 / (problem_.roll_sum_max * problem_.roll_sum_max);
  const double wrist_scale = 1.0 / (problem_.wrist_rate_max * problem_.wrist_rate_max);
  double effort = 0.0;
  for (int k = 0; k < problem_.intervals; ++k) {
    const double roll = x[problem_.rollIndex(k)];
    const double wrist = x[problem_.wristRateIndex(k)];
    effort += roll * roll * roll_scale + wrist * wrist * wrist_scale;
    grad_f[problem_.rollIndex(k)] = 2.0 * problem_.effort_weight * h * roll * roll_scale;
    grad_f[problem_.wristRateIndex(k)] = 2.0 * problem_.effort_weight * h * wrist * wrist_scale;
  }
  // The change p_s - p_{s-1} pulls on both its ends.
  for (int segment = 1; segment < problem_.segments; ++segment) {
    const int pitch = problem_.pitchIndex(segment);
    const int before = problem_.pitchIndex(segment - 1);
    const double slope =
        pitch_weight * smoothAbsSlope(x[pitch] - x[before], problem_.pitch_smoothing);
    grad_f[pitch] += slope;
    grad_f[before] -= slope;
  }
  grad_f[problem_.intervalIndex()] =
      problem_.time_weight * problem_.intervals + problem_.effort_weight * effort;
  return true;
}

bool ReorientationNlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index,
                              Ipopt::Number* g) {
  const double h = x[problem_.intervalIndex()];
  double wrist_rate_sum = 0.0;
  for (int k = 0; k < problem_.intervals; ++k) {
    const std::array<int, 9> columns = defectColumns(problem_, k);
    double local[9];
    for (int v = 0; v < 9; ++v)
      local[v] = x[columns[v]];
    Eigen::Vector3d defect;
    rollingDefect<double>(problem_, k, local, defect, nullptr);
    for (int i = 0; i < 3; ++i)
      g[problem_.defectRow(k) + i] = defect[i];
    wrist_rate_sum += x[problem_.wristRateIndex(k)];
  }
  g[problem_.wristRow()] =
      x[problem_.finalWristIndex()] - problem_.initial_wrist - h * wrist_rate_sum;
  const std::array<int, 4> terminal_columns = terminalColumns(problem_);
  double terminal_local[4];
  for (int v = 0; v < 4; ++v)
    terminal_local[v] = x[terminal_columns[v]];
  Eigen::Vector3d terminal;
  terminalError<double>(problem_, terminal_local, terminal, nullptr);
  for (int i = 0; i < 3; ++i)
    g[problem_.terminalRow() + i] = terminal[i];
  for (int segment = 1; segment < problem_.segments; ++segment) {
    g[problem_.pressRow(segment)] =
        problem_.press_direction[static_cast<std::size_t>(segment)] *
        (x[problem_.pitchIndex(segment)] - x[problem_.pitchIndex(segment - 1)]);
  }
  return true;
}

bool ReorientationNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index,
                                  Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
                                  Ipopt::Number* values) {
  const int h_index = problem_.intervalIndex();
  int entry = 0;
  for (int k = 0; k < problem_.intervals; ++k) {
    const std::array<int, 9> columns = defectColumns(problem_, k);
    if (values == nullptr) {
      for (int i = 0; i < 3; ++i) {
        for (int col : columns) {
          iRow[entry] = problem_.defectRow(k) + i;
          jCol[entry++] = col;
        }
      }
      continue;
    }
    double local[9];
    for (int v = 0; v < 9; ++v)
      local[v] = x[columns[v]];
    Eigen::Vector3d defect;
    Eigen::Matrix<double, 3, 9> jacobian;
    rollingDefect<double>(problem_, k, local, defect, &jacobian);
    for (int i = 0; i < 3; ++i) {
      for (int v = 0; v < 9; ++v)
        values[entry++] = jacobian(i, v);
    }
  }

  // Wrist sum: wrist_N - wrist_0 - h * sum(w_k).
  if (values == nullptr) {
    iRow[entry] = problem_.wristRow();
    jCol[entry++] = problem_.finalWristIndex();
    for (int k = 0; k < problem_.intervals; ++k) {
      iRow[entry] = problem_.wristRow();
      jCol[entry++] = problem_.wristRateIndex(k);
    }
    iRow[entry] = problem_.wristRow();
    jCol[entry++] = h_index;
  } else {
    const double h = x[h_index];
    double wrist_rate_sum = 0.0;
    values[entry++] = 1.0;
    for (int k = 0; k < problem_.intervals; ++k) {
      values[entry++] = -h;
      wrist_rate_sum += x[problem_.wristRateIndex(k)];
    }
    values[entry++] = -wrist_rate_sum;
  }

  const std::array<int, 4> terminal_columns = terminalColumns(problem_);
  if (values == nullptr) {
    for (int i = 0; i < 3; ++i) {
      for (int col : terminal_columns) {
        iRow[entry] = problem_.terminalRow() + i;
        jCol[entry++] = col;
      }
    }
    for (int segment = 1; segment < problem_.segments; ++segment) {
      iRow[entry] = problem_.pressRow(segment);
      jCol[entry++] = problem_.pitchIndex(segment);
      iRow[entry] = problem_.pressRow(segment);
      jCol[entry++] = problem_.pitchIndex(segment - 1);
    }
    return true;
  }
  double local[4];
  for (int v = 0; v < 4; ++v)
    local[v] = x[terminal_columns[v]];
  Eigen::Vector3d terminal;
  Eigen::Matrix<double, 3, 4> jacobian;
  terminalError<double>(problem_, local, terminal, &jacobian);
  for (int i = 0; i < 3; ++i) {
    for (int v = 0; v < 4; ++v)
      values[entry++] = jacobian(i, v);
  }
  for (int segment = 1; segment < problem_.segments; ++segment) {
    const double direction = problem_.press_direction[static_cast<std::size_t>(segment)];
    values[entry++] = direction;
    values[entry++] = -direction;
  }
  return true;
}

bool ReorientationNlp::eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor,
                              Ipopt::Index, const Ipopt::Number* lambda, bool, Ipopt::Index,
                              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (values == nullptr) {
    for (std::size_t e = 0; e < hessian_entries_.size(); ++e) {
      iRow[e] = hessian_entries_[e].first;
      jCol[e] = hessian_entries_[e].second;
    }
    return true;
  }
  std::fill(values, values + hessian_entries_.size(), 0.0);
  const int h_index = problem_.intervalIndex();
  const double h = x[h_index];

  for (int k = 0; k < problem_.intervals; ++k) {
    const std::array<int, 9> columns = defectColumns(problem_, k);
    double local[9];
    for (int v = 0; v < 9; ++v)
      local[v] = x[columns[v]];
    Eigen::Matrix<double, 9, 9> curvature;
    rollingDefectCurvature(problem_, k, local, lambda + problem_.defectRow(k), curvature);
    const int* slot = defect_slots_.data() + static_cast<std::ptrdiff_t>(45) * k;
    for (int i = 0; i < 9; ++i) {
      for (int j = 0; j <= i; ++j)
        values[*slot++] += 0.5 * (curvature(j, i) + curvature(i, j));
    }
    // Wrist sum wrist_N - wrist_0 - h * sum(w_k): only the bilinear terms curve.
    values[interval_slots_[k].wrist_h] -= lambda[problem_.wristRow()];
  }

  const std::array<int, 4> terminal_columns = terminalColumns(problem_);
  Terminal4 terminal_local[4];
  for (int v = 0; v < 4; ++v)
    terminal_local[v] = Terminal4(x[terminal_columns[v]], 4, v);
  Vector3<Terminal4> terminal;
  Eigen::Matrix<Terminal4, 3, 4> terminal_jacobian;
  terminalError<Terminal4>(problem_, terminal_local, terminal, &terminal_jacobian);
  const int t = problem_.terminalRow();
  const int* terminal_slot = terminal_slots_.data();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j <= i; ++j) {
      double sum = 0.0;
      for (int r = 0; r < 3; ++r) {
        sum +=
            lambda[t + r] * 0.5 *
            (terminal_jacobian(r, i).derivatives()[j] + terminal_jacobian(r, j).derivatives()[i]);
      }
      values[*terminal_slot++] += sum;
    }
  }

  // Objective: effort h * (s^2 / S^2 + w^2 / W^2) and the smoothed pitch changes.
  const double roll_scale = 1.0 / (problem_.roll_sum_max * problem_.roll_sum_max);
  const double wrist_scale = 1.0 / (problem_.wrist_rate_max * problem_.wrist_rate_max);
  const double pitch_weight =
      problem_.time_weight / problem_.pitch_rate_max + problem_.pitch_change_weight;
  const double effort = obj_factor * problem_.effort_weight;
  for (int k = 0; k < problem_.intervals; ++k) {
    const IntervalSlots& slots = interval_slots_[k];
    values[slots.roll_roll] += 2.0 * effort * h * roll_scale;
    values[slots.roll_h] += 2.0 * effort * x[problem_.rollIndex(k)] * roll_scale;
    values[slots.wrist_wrist] += 2.0 * effort * h * wrist_scale;
    values[slots.wrist_h] += 2.0 * effort * x[problem_.wristRateIndex(k)] * wrist_scale;
  }
  for (int segment = 1; segment < problem_.segments; ++segment) {
    const PressSlots& slots = press_slots_[static_cast<std::size_t>(segment)];
    const double change = x[problem_.pitchIndex(segment)] - x[problem_.pitchIndex(segment - 1)];
    const double curvature =
        obj_factor * pitch_weight * smoothAbsCurvature(change, problem_.pitch_smoothing);
    values[slots.pitch_pitch] += curvature;
    values[slots.previous_previous] += curvature;
    values[slots.pitch_previous] -= curvature;
  }
  return true;
}

void ReorientationNlp::finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number* x,
                                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index m,
                                         const Ipopt::Number* g, const Ipopt::Number*,
                                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                                         Ipopt::IpoptCalculatedQuantities*) {
  solution_ = ShootingControls{};
  solution_.interval = x[problem_.intervalIndex()];
  for (int k = 0; k < problem_.intervals; ++k) {
    solution_.pitch.push_back(x[problem_.pitchIndex(problem_.segment_of[k])]);
    solution_.roll_sum.push_back(x[problem_.rollIndex(k)]);
    solution_.wrist_rate.push_back(x[problem_.wristRateIndex(k)]);
  }
  objective_ = obj_value;
  iterations_ = ip_data != nullptr ? ip_data->iter_count() : 0;
  violation_ = 0.0;
  for (int j = 0; j < m; ++j)
    violation_ = std::max(violation_, std::abs(g[j]));
}

}  // namespace tactex::control::detail
