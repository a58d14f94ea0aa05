// Exact polar contours of one sampled surface, seen along world z: the definition the fit
// scores rest on (the same as the ground-truth insertion error).
//
// A sample is the closed star-shaped mesh over the direction grid (vertex i = r_i d_i, the
// grid's triangles). The polar angle is cut into `bins` bins, bin k centred at
// theta_k = 2 pi k / bins and covering theta_k +- pi / bins (closed). A bin's contour value is
// the largest projected radius of any surface point whose polar angle lies in the bin, 0 if
// none: computed exactly from vertices, edge crossings of bin boundaries and, for sections,
// the triangles clipped to each slab, so a sparse grid is never optimistic.
// Slabs: slab s covers world z in [z0 + s w, z0 + (s + 1) w] (closed), a point on a plane
// between two slabs belongs to both.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "tactex/estimation/belief/direction_grid.hpp"

namespace tactex::estimation {

class SectionContourer {
 public:
  // Throws std::invalid_argument when bins < 16 or the grid is missing.
  SectionContourer(std::shared_ptr<const DirectionGrid> grid, int bins);

  [[nodiscard]] int bins() const { return bins_; }
  [[nodiscard]] const DirectionGrid& grid() const { return *grid_; }

  // Surface points of one sample turned into the world: column i = rotation * r_i d_i.
  void surfacePoints(const Eigen::Matrix3d& rotation,
                     const Eigen::Ref<const Eigen::VectorXd>& radius,
                     Eigen::Matrix3Xd& points) const;

  // Whole-surface contour (bins values), from vertices and edges.
  void outline(const Eigen::Matrix3Xd& points, Eigen::VectorXd& contour) const;

  // Per-slab contours: contours is resized to bins x slabs (column s = slab s).
  void sections(const Eigen::Matrix3Xd& points, double z0, double slab_width, int slabs,
                Eigen::MatrixXd& contours) const;

  // The section scores the contours of sections() give against a hole,
  // scores(s, j) = min_k (hole[k] - contour_s(k)) of sample j, for surfaces whose vertex i is
  // radius(i, j) * rotated_directions.col(i) (the grid directions turned into the world):
  // the same values as from sections(), but pieces that cannot lower a slab's score below
  // what its vertices already give are skipped, and what only depends on the rotation is
  // computed once for all samples. hole_radii has bins entries.
  void sectionScores(const Eigen::Matrix3Xd& rotated_directions, const Eigen::MatrixXd& radius,
                     double z0, double slab_width, int slabs, const Eigen::VectorXd& hole_radii,
                     Eigen::MatrixXd& scores) const;

  // Raises row[k] to the largest radius segment p-q reaches in bin k (row has bins entries).
  void addSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& q, double* row) const;

  [[nodiscard]] int binOf(double x, double y) const;

 private:
  struct ScorePruning;
  // sections(), skipping the pieces `pruning` rules out (none when it is null).
  void clippedContours(const Eigen::Matrix3Xd& points, double z0, double slab_width, int slabs,
                       Eigen::MatrixXd& contours, ScorePruning* pruning) const;
  // addSegment with the endpoints' radii and bins already known.
  void addBinnedSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& q, double rp, double rq,
                        int kp, int kq, double* row) const;

  std::shared_ptr<const DirectionGrid> grid_;
  int bins_;
  double bin_width_;
  Eigen::Matrix2Xi edges_;                // each grid edge once
  Eigen::Matrix2Xd boundary_directions_;  // unit vector at the upper boundary of each bin
};

// Unique undirected edges of a triangulation (smaller index first).
[[nodiscard]] Eigen::Matrix2Xi uniqueEdges(const Eigen::Matrix3Xi& triangles);

}  // namespace tactex::estimation
