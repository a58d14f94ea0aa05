// The ground-truth insertion error of an object mesh in an orientation against a hole contour,
// computed from the mesh (DESIGN.md "Insertion error"; the scorer of the exploration issue
// applies the same definition to sampled shapes).
//
// Definition. The object is held in orientation R (world <- object rotation) with its own
// origin on the hole axis; the insertion axis is world z. The object's z extent
// [z_min, z_max] is cut into slabs of uniform width w starting at z_min (the leading end);
// the last slab may reach past z_max. Each slab's part of the surface is projected onto the
// xy plane and described by its polar contour about the origin: r_contour(theta) is the
// outermost projected point at polar angle theta. The angle is divided into n bins, bin k
// centred at theta_k = 2 pi k / n and covering theta_k +- pi / n; a bin's contour value is the
// largest radius over its whole interval (computed exactly from the clipped triangles' edges,
// so it is never optimistic), 0 where the slab has no material. Then
//   section score S_s = min_k (r_hole(theta_k) - r_contour_s[k]),
//   orientation score S = min_s S_s  (= the same with the whole object's outline),
// the paper's Eq. 3 and 4. The insertion error is how far the outline sticks out of the hole:
// the largest Euclidean distance from a point of the outline (each bin's radius at both ends of
// its interval) to the region inside the hole's contour, 0 when the outline lies inside. It is
// at most the radial shortfall max(0, -S), and much less where an outline's sharp radial step
// (an arm's side) stands beside the hole's: turning an arm by a few degrees moves its side
// sideways by a millimetre or so, which a chamfer of that width guides in, while the radial
// shortfall there is the arm's whole height. An outline stays within an error e exactly when it
// lies inside the hole grown by e (robot/polar_region.hpp), which is how the hole generator and
// the scorer test it.
// Units are those of the mesh (metres in the project).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "tactex/geometry/triangle_mesh.hpp"
#include "tactex/robot/hole_contour.hpp"
#include "tactex/robot/polar_region.hpp"

namespace tactex::sim {

struct InsertionErrorOptions {
  double slab_width = 0.005;  // m
  int angle_bins = 720;       // 0.5 degree bins
};

// Polar contours of a mesh seen along world z, for any orientation. Keeps per-mesh data
// (edges, faces) and scratch buffers, so a call allocates nothing once the buffers have grown;
// not thread-safe: use one projector per thread.
class PolarProjector {
 public:
  // Throws std::invalid_argument when the mesh is not a closed, consistently oriented manifold
  // (requireClosedManifold), or angle_bins < 16.
  PolarProjector(const geometry::TriangleMesh& mesh, int angle_bins);

  [[nodiscard]] int angleBins() const { return bins_; }
  [[nodiscard]] double binWidth() const { return bin_width_; }
  [[nodiscard]] int edgeCount() const { return static_cast<int>(edges_.cols()); }

  // The whole object's outline: outline[k] = outermost projected radius in bin k.
  void outline(const Eigen::Matrix3d& world_from_object, Eigen::VectorXd& outline);

  // One column per slab (column 0 the lowest), one row per bin; slab s covers
  // [z_min + s w, z_min + (s + 1) w]. Returns z_min.
  double sectionContours(const Eigen::Matrix3d& world_from_object, double slab_width,
                         Eigen::MatrixXd& contours);

 private:
  void rotateVertices(const Eigen::Matrix3d& world_from_object);
  void rasterize(const Eigen::Vector2d& p, const Eigen::Vector2d& q, double* row) const;
  void rasterizeKnown(const Eigen::Vector2d& p, double rp, int kp, const Eigen::Vector2d& q,
                      double rq, int kq, double* row) const;
  void rasterizeVertexEdge(int a, int b, double* row) const;
  int binOf(const Eigen::Vector2d& p) const;

  int bins_;
  double bin_width_;
  Eigen::Matrix3Xd vertices_;
  Eigen::Matrix3Xi faces_;
  Eigen::Matrix2Xi edges_;
  Eigen::Matrix2Xi edge_faces_;           // the two faces of each edge, or -1 -1
  Eigen::Matrix3Xd face_normals_;         // object frame, unnormalized
  Eigen::Matrix2Xd boundary_directions_;  // unit vector at each bin's upper boundary angle
  // Per-call scratch: rotated vertices, their radius and bin.
  Eigen::Matrix3Xd rotated_;
  Eigen::VectorXd vertex_radius_;
  Eigen::VectorXi vertex_bin_;
  Eigen::VectorXd facing_;  // world z of each face normal
};

// The insertion error of a binned outline (outline[k] the outermost radius over bin k, as
// PolarProjector::outline gives it) against a hole sampled at the same bin centres. Throws
// std::invalid_argument when the sizes differ.
[[nodiscard]] double outlinePenetration(const robot::PolarRegion& hole,
                                        const Eigen::VectorXd& outline);

struct InsertionResult {
  double z_min = 0.0;              // world z of the lowest point (slab 0 starts here)
  Eigen::VectorXd section_scores;  // S_s per slab, lowest first (m)
  double orientation_score = 0.0;  // min of section_scores (m)
  double insertion_error = 0.0;    // outlinePenetration, at most max(0, -orientation_score) (m)
};

// The measure for one mesh against one hole. Not thread-safe (it owns a PolarProjector).
class InsertionErrorEvaluator {
 public:
  InsertionErrorEvaluator(const geometry::TriangleMesh& mesh, const robot::HoleContour& hole,
                          InsertionErrorOptions options = {});

  // Full result with the per-section scores.
  [[nodiscard]] InsertionResult evaluate(const Eigen::Matrix3d& world_from_object);
  // Orientation score only, from the outline (no slabs needed for the minimum).
  [[nodiscard]] double orientationScore(const Eigen::Matrix3d& world_from_object);
  [[nodiscard]] double insertionError(const Eigen::Matrix3d& world_from_object);

  // r_hole at the bin centres, and the last section contours computed (columns: slabs).
  [[nodiscard]] const Eigen::VectorXd& holeRadii() const { return hole_region_.radii(); }
  [[nodiscard]] const Eigen::MatrixXd& lastSectionContours() const { return contours_; }
  [[nodiscard]] PolarProjector& projector() { return projector_; }
  [[nodiscard]] const InsertionErrorOptions& options() const { return options_; }

 private:
  InsertionErrorOptions options_;
  PolarProjector projector_;
  robot::PolarRegion hole_region_;  // the hole at the outline's bin centres
  Eigen::VectorXd outline_;
  Eigen::MatrixXd contours_;
};

// min_k (hole[k] - contour[(k - shift) mod n]): the score of a contour turned by `shift` bins
// about the axis (counter-clockwise). Stops early, returning a value <= give_up_below, once the
// running minimum falls to give_up_below or lower.
[[nodiscard]] double shiftedContourScore(const Eigen::VectorXd& hole,
                                         const Eigen::VectorXd& contour, int shift,
                                         double give_up_below);

}  // namespace tactex::sim
