// A least-squares pose graph over SE(3): nodes are object poses (hand <- object) at keyframes,
// edges are relative measurements (odometry, sequential ICP, loop-closure ICP) with their
// information matrices. Node 0 is held fixed (it defines the object frame).
//
// Why Levenberg-Marquardt with Eigen rather than PCL's LUM: LUM re-derives its constraints from
// point correspondences of the stored clouds, so it cannot take the odometry edges or the
// per-direction information of degenerate ICP results (zero along a sphere's rotations),
// which is exactly what keeps the graph well posed here; and the graph is small and sparse
// (a chain plus a few loops), so one sparse LDL^T per damping attempt solves it.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "tactex/geometry/se3.hpp"

namespace tactex::estimation {

struct PoseGraphEdge {
  int from = 0;
  int to = 0;
  Eigen::Isometry3d measured = Eigen::Isometry3d::Identity();  // X_from^-1 X_to
  geometry::Matrix6d information =
      geometry::Matrix6d::Identity();  // of the right twist on `measured`
};

struct PoseGraphSummary {
  int iterations = 0;
  double initial_cost = 0.0;  // 0.5 sum e^T Lambda e
  double final_cost = 0.0;
  bool converged = false;
};

class PoseGraph {
 public:
  // Node 0 is fixed whatever `fixed` says.
  int addNode(const Eigen::Isometry3d& pose, bool fixed = false);
  // Throws std::invalid_argument on an unknown node, a self edge, or an information matrix
  // that is not finite, symmetric and positive semi-definite.
  void addEdge(const PoseGraphEdge& edge);

  [[nodiscard]] int nodeCount() const { return static_cast<int>(poses_.size()); }
  [[nodiscard]] int edgeCount() const { return static_cast<int>(edges_.size()); }
  [[nodiscard]] const Eigen::Isometry3d& pose(int node) const { return poses_.at(node); }
  [[nodiscard]] bool fixed(int node) const { return node == 0 || fixed_.at(node); }
  [[nodiscard]] const std::vector<PoseGraphEdge>& edges() const { return edges_; }

  // Residual twist of an edge at the current poses: log(Z^-1 X_from^-1 X_to).
  [[nodiscard]] geometry::Vector6d residual(const PoseGraphEdge& edge) const;
  [[nodiscard]] double cost() const;

  // Levenberg-Marquardt with right perturbations X <- X exp(delta): the Gauss-Newton step,
  // damped toward the gradient while it would raise the cost; stops when the step is below
  // `step_tolerance` (largest twist component) or no damped step lowers the cost. Throws
  // std::runtime_error when a free node is not connected to a fixed one (the system is
  // singular there). Fixed nodes never move.
  PoseGraphSummary optimize(int max_iterations = 20, double step_tolerance = 1e-9);

 private:
  std::vector<Eigen::Isometry3d> poses_;
  std::vector<bool> fixed_;
  std::vector<PoseGraphEdge> edges_;
};

}  // namespace tactex::estimation
