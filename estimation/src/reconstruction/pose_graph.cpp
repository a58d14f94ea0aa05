// Sparse Levenberg-Marquardt on SE(3). Each edge couples two 6-blocks; the normal equations are
// assembled as triplets, their pattern analysed once per optimize() call, and factored with
// Eigen::SimplicialLDLT each iteration.
#include "tactex/estimation/reconstruction/pose_graph.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace tactex::estimation {
namespace {

// Right Jacobian inverse of SE(3) to first order, J_r^-1(e) ~ I + ad(e)/2: keeps the steps
// accurate while loop residuals are still tens of degrees.
geometry::Matrix6d inverseRightJacobian(const geometry::Vector6d& e) {
  geometry::Matrix6d ad = geometry::Matrix6d::Zero();
  ad.topLeftCorner<3, 3>() = geometry::skew(e.head<3>());
  ad.bottomRightCorner<3, 3>() = geometry::skew(e.head<3>());
  ad.bottomLeftCorner<3, 3>() = geometry::skew(e.tail<3>());
  return geometry::Matrix6d::Identity() + 0.5 * ad;
}

constexpr double kMinDamping = 1e-6;  // share of the Hessian's diagonal
constexpr int kMaxDampingAttempts = 12;

int findRoot(std::vector<int>& parent, int node) {
  while (parent[node] != node)
    node = parent[node] = parent[parent[node]];
  return node;
}

}  // namespace

int PoseGraph::addNode(const Eigen::Isometry3d& pose, bool fixed) {
  if (!pose.matrix().allFinite())
    throw std::invalid_argument("PoseGraph::addNode: pose not finite");
  poses_.push_back(pose);
  fixed_.push_back(fixed || poses_.size() == 1);
  return nodeCount() - 1;
}

void PoseGraph::addEdge(const PoseGraphEdge& edge) {
  std::ostringstream message;
  if (edge.from < 0 || edge.from >= nodeCount() || edge.to < 0 || edge.to >= nodeCount() ||
      edge.from == edge.to) {
    message << "PoseGraph::addEdge: edge " << edge.from << " -> " << edge.to << " with "
            << nodeCount() << " nodes, expected two distinct existing nodes";
    throw std::invalid_argument(message.str());
  }
  const geometry::Matrix6d& info = edge.information;
  if (!info.allFinite() || !edge.measured.matrix().allFinite() ||
      (info - info.transpose()).norm() > 1e-9 * (1.0 + info.norm()) ||
      Eigen::SelfAdjointEigenSolver<geometry::Matrix6d>(info).eigenvalues().minCoeff() <
          -1e-9 * (1.0 + info.norm())) {
    message << "PoseGraph::addEdge: edge " << edge.from << " -> " << edge.to
            << " has a non-finite measurement or an information matrix that is not symmetric "
               "positive semi-definite";
    throw std::invalid_argument(message.str());
  }
  edges_.push_back(edge);
}

geometry::Vector6d PoseGraph::residual(const PoseGraphEdge& edge) const {
  return geometry::se3Log(edge.measured.inverse() * poses_[edge.from].inverse() * poses_[edge.to]);
}

double PoseGraph::cost() const {
  double total = 0.0;
  for (const PoseGraphEdge& edge : edges_) {
    const geometry::Vector6d e = residual(edge);
    total += 0.5 * e.dot(edge.information * e);
  }
  return total;
}

PoseGraphSummary PoseGraph::optimize(int max_iterations, double step_tolerance) {
  PoseGraphSummary summary;
  summary.initial_cost = summary.final_cost = cost();
  // Each free node's variables are a 6-block of the system, in node order; fixed nodes have
  // none (-1).
  std::vector<int> first_variable(nodeCount(), -1);
  int free_nodes = 0;
  for (int node = 0; node < nodeCount(); ++node)
    if (!fixed_[node]) first_variable[node] = 6 * free_nodes++;
  if (free_nodes <= 0) {
    summary.converged = true;
    return summary;
  }
  // Every fixed node joins one set (the fixed world); a free node outside it is singular.
  std::vector<int> parent(nodeCount());
  std::iota(parent.begin(), parent.end(), 0);
  for (int node = 1; node < nodeCount(); ++node)
    if (fixed_[node]) parent[findRoot(parent, node)] = findRoot(parent, 0);
  for (const PoseGraphEdge& edge : edges_) {
    parent[findRoot(parent, edge.from)] = findRoot(parent, edge.to);
  }
  for (int node = 1; node < nodeCount(); ++node) {
    if (findRoot(parent, node) != findRoot(parent, 0)) {
      throw std::runtime_error("PoseGraph::optimize: node " + std::to_string(node) +
                               " is not connected to a fixed node");
    }
  }

  const int size = 6 * free_nodes;
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(edges_.size() * 4 * 36);
  Eigen::VectorXd gradient(size);
  Eigen::SparseMatrix<double> hessian(size, size);
  Eigen::SparseMatrix<double> damped(size, size);
  double damping = kMinDamping;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  bool pattern_known = false;

  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    triplets.clear();
    gradient.setZero();
    for (const PoseGraphEdge& edge : edges_) {
      const geometry::Vector6d e = residual(edge);
      const geometry::Matrix6d jr_inv = inverseRightJacobian(e);
      const geometry::Matrix6d j_to = jr_inv;
      const geometry::Matrix6d j_from =
          -jr_inv * geometry::adjoint(poses_[edge.to].inverse() * poses_[edge.from]);
      const int nodes[2] = {edge.from, edge.to};
      const geometry::Matrix6d* jacobians[2] = {&j_from, &j_to};
      for (int a = 0; a < 2; ++a) {
        if (first_variable[nodes[a]] < 0) continue;  // a fixed node has no variables
        const int row = first_variable[nodes[a]];
        gradient.segment<6>(row) += jacobians[a]->transpose() * edge.information * e;
        for (int b = 0; b < 2; ++b) {
          if (first_variable[nodes[b]] < 0) continue;
          const int col = first_variable[nodes[b]];
          const geometry::Matrix6d block =
              jacobians[a]->transpose() * edge.information * *jacobians[b];
          for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j)
              triplets.emplace_back(row + i, col + j, block(i, j));
        }
      }
    }
    hessian.setFromTriplets(triplets.begin(), triplets.end());
    if (!pattern_known) {
      solver.analyzePattern(hessian);
      pattern_known = true;
    }
    const Eigen::VectorXd diagonal = hessian.diagonal();
    const std::vector<Eigen::Isometry3d> previous = poses_;
    bool accepted = false;
    double step_norm = 0.0;
    // Levenberg-Marquardt: a loop closing tens of degrees of drift leaves the linearization
    // far from the solution, where the plain Gauss-Newton step can raise the cost; damping
    // shortens it toward the gradient until it falls.
    for (int attempt = 0; attempt < kMaxDampingAttempts && !accepted; ++attempt) {
      damped = hessian;
      for (int i = 0; i < size; ++i)
        damped.coeffRef(i, i) += damping * (diagonal[i] + 1e-12);
      solver.factorize(damped);
      if (solver.info() != Eigen::Success) {
        throw std::runtime_error(
            "PoseGraph::optimize: normal equations are singular (an "
            "unconstrained direction without odometry?)");
      }
      const Eigen::VectorXd step = -solver.solve(gradient);
      for (int node = 1; node < nodeCount(); ++node) {
        if (first_variable[node] < 0) continue;
        // Kept on SO(3) over many updates.
        poses_[node] = geometry::nearestRigid(
            previous[node] * geometry::se3Exp(step.segment<6>(first_variable[node])));
      }
      const double new_cost = cost();
      if (new_cost <= summary.final_cost * (1.0 + 1e-12) + 1e-300) {
        accepted = true;
        summary.final_cost = new_cost;
        step_norm = step.lpNorm<Eigen::Infinity>();
        damping = std::max(kMinDamping, 0.1 * damping);
      } else {
        poses_ = previous;
        damping *= 10.0;
      }
    }
    summary.iterations = iteration + 1;
    if (!accepted || step_norm < step_tolerance) {
      summary.converged = true;
      break;
    }
  }
  return summary;
}

}  // namespace tactex::estimation
