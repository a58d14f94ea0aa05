// A slow, obviously correct scorer to check the fast one against: every orientation is
// rotated from scratch (no shift trick, no mirror twins), every triangle of every sample is
// filled with a dense lattice of points, and each point raises the contour of its slab and
// angle bin. Dense points never leave the surface, so the reference contour is at most the
// exact one and approaches it as the lattice spacing shrinks.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "tactex/estimation/belief/direction_grid.hpp"

namespace tactex::estimation::testing {

struct ReferenceSampleScores {
  std::vector<double> sections;  // per slab, slab 0 starting at z0
  double orientation = 0.0;      // min over the whole surface
};

inline int referenceBin(double x, double y, int bins) {
  const double width = 2.0 * M_PI / bins;
  int k = static_cast<int>(std::floor(std::atan2(y, x) / width + 0.5)) % bins;
  return k < 0 ? k + bins : k;
}

inline ReferenceSampleScores referenceScores(const DirectionGrid& grid,
                                             const Eigen::VectorXd& radius,
                                             const Eigen::Matrix3d& rotation,
                                             const Eigen::VectorXd& hole_at_bins, double z0,
                                             double slab_width, int slabs, double spacing) {
  const int bins = static_cast<int>(hole_at_bins.size());
  Eigen::MatrixXd contour = Eigen::MatrixXd::Zero(bins, slabs);
  Eigen::VectorXd outline = Eigen::VectorXd::Zero(bins);
  const Eigen::Matrix3Xi& triangles = grid.triangles();
  for (int f = 0; f < triangles.cols(); ++f) {
    Eigen::Vector3d corner[3];
    for (int k = 0; k < 3; ++k) {
      corner[k] = rotation * (radius[triangles(k, f)] * grid.directions().col(triangles(k, f)));
    }
    const double longest = std::max({(corner[1] - corner[0]).norm(), (corner[2] - corner[1]).norm(),
                                     (corner[0] - corner[2]).norm()});
    const int n = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        const Eigen::Vector3d p = corner[0] +
                                  (static_cast<double>(i) / n) * (corner[1] - corner[0]) +
                                  (static_cast<double>(j) / n) * (corner[2] - corner[0]);
        const int k = referenceBin(p.x(), p.y(), bins);
        const double r = std::hypot(p.x(), p.y());
        outline[k] = std::max(outline[k], r);
        const int s =
            std::clamp(static_cast<int>(std::floor((p.z() - z0) / slab_width)), 0, slabs - 1);
        contour(k, s) = std::max(contour(k, s), r);
      }
    }
  }
  ReferenceSampleScores out;
  for (int s = 0; s < slabs; ++s)
    out.sections.push_back((hole_at_bins - contour.col(s)).minCoeff());
  out.orientation = (hole_at_bins - outline).minCoeff();
  return out;
}

}  // namespace tactex::estimation::testing
