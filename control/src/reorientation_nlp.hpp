// Private to tactex::control: the multiple-shooting problem of reorientation_planner.hpp as
// an Ipopt TNLP, for one pitch structure: the N intervals fall into S consecutive segments of
// one roller pitch each, segment 0 at the pitch the rollers have now, and each later segment
// begins with a pitch change under surface press. Variable layout: knot k = 0..N holds the
// chart coordinates phi_k (3); interval k holds [roll_sum_k, wrist_rate_k] after the knots;
// then the S segment pitches, the final wrist angle and the interval length h. The wrist angle
// enters only the terminal error, and it is linear in the controls, so one constraint
// wrist_N = wrist_0 + h * sum(w_k) replaces a wrist state per knot (a smaller KKT system for
// the same problem). Constraints: the 3 N rotation defects, the wrist sum, the terminal error
// (zero, or within a box when the request allows a final error), and one linear row per press
// that keeps its pitch change at least min_press_change in the direction it was seeded with,
// so every planned press is a real one.
#pragma once

#include <Eigen/Core>
#include <IpTNLP.hpp>
#include <utility>
#include <vector>

namespace tactex::control::detail {

// Per-interval controls (a seed or a solution); pitch is constant within each segment.
struct ShootingControls {
  std::vector<double> pitch;
  std::vector<double> roll_sum;
  std::vector<double> wrist_rate;
  double interval = 0.0;
};

struct ShootingProblem {
  int intervals = 0;
  double rolling_gain = 0.0;  // -r / (2d): object rad per roll-sum rad
  double initial_pitch = 0.0;
  double initial_wrist = 0.0;
  Eigen::Matrix3d target = Eigen::Matrix3d::Identity();  // flange <- object
  std::vector<Eigen::Matrix3d> reference;                // hand <- object charts, N + 1
  double pitch_min = 0.0, pitch_max = 0.0;
  double roll_sum_max = 0.0, wrist_rate_max = 0.0, pitch_rate_max = 0.0;
  double interval_min = 0.0, interval_max = 0.0;
  double time_weight = 0.0, effort_weight = 0.0, pitch_change_weight = 0.0;
  double pitch_smoothing = 0.0;
  // Pitch structure: segment_of[k] for each interval (non-decreasing, from 0 to segments - 1,
  // every segment non-empty); press_direction[s] = +1 or -1 for s >= 1 (entry 0 unused).
  int segments = 1;
  std::vector<int> segment_of;
  std::vector<double> press_direction;
  double min_press_change = 0.0;  // rad
  double terminal_box = 0.0;      // rad, per component of the terminal error; 0: exact

  [[nodiscard]] int knotOffset(int k) const { return 3 * k; }
  [[nodiscard]] int rollIndex(int k) const { return 3 * (intervals + 1) + 2 * k; }
  [[nodiscard]] int wristRateIndex(int k) const { return rollIndex(k) + 1; }
  [[nodiscard]] int pitchIndex(int segment) const {
    return 3 * (intervals + 1) + 2 * intervals + segment;
  }
  [[nodiscard]] int finalWristIndex() const { return pitchIndex(segments); }
  [[nodiscard]] int intervalIndex() const { return finalWristIndex() + 1; }
  [[nodiscard]] int variableCount() const { return intervalIndex() + 1; }
  [[nodiscard]] int defectRow(int k) const { return 3 * k; }
  [[nodiscard]] int wristRow() const { return 3 * intervals; }
  [[nodiscard]] int terminalRow() const { return 3 * intervals + 1; }
  [[nodiscard]] int pressRow(int segment) const { return 3 * intervals + 3 + segment; }
  [[nodiscard]] int constraintCount() const { return 3 * intervals + 3 + segments; }
  // The first interval of each segment, and one past the last for segments.
  [[nodiscard]] std::vector<int> segmentStarts() const;
};

// Hand <- object orientations at the knots when `controls` are applied from `start`.
std::vector<Eigen::Matrix3d> integrateHandOrientations(const ShootingProblem& problem,
                                                       const Eigen::Matrix3d& start_in_hand,
                                                       const ShootingControls& controls);

class ReorientationNlp : public Ipopt::TNLP {
 public:
  ReorientationNlp(const ShootingProblem& problem, const ShootingControls& guess);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess,
              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  [[nodiscard]] const ShootingControls& solution() const { return solution_; }
  [[nodiscard]] double objective() const { return objective_; }
  [[nodiscard]] int iterations() const { return iterations_; }
  [[nodiscard]] double constraintViolation() const { return violation_; }

 private:
  // Index into the Hessian's value array of the lower-triangle entry (row, col).
  int hessianSlot(int row, int col) const;
  void buildHessianStructure();

  // Hessian value slots of the objective terms of one interval and of one press (s >= 1).
  struct IntervalSlots {
    int roll_roll = -1, roll_h = -1, wrist_wrist = -1, wrist_h = -1;
  };
  struct PressSlots {
    int pitch_pitch = -1, previous_previous = -1, pitch_previous = -1;
  };

  ShootingProblem problem_;
  ShootingControls guess_;
  std::vector<std::pair<int, int>> hessian_entries_;  // (row, col), row >= col, sorted
  std::vector<int> defect_slots_;                     // 45 per interval, lower triangle 9 x 9
  std::vector<IntervalSlots> interval_slots_;
  std::vector<PressSlots> press_slots_;  // entry s for the press before segment s; 0 unused
  std::vector<int> terminal_slots_;      // 10, lower triangle 4 x 4

  ShootingControls solution_;
  double objective_ = 0.0;
  int iterations_ = 0;
  double violation_ = 0.0;
};

}  // namespace tactex::control::detail
