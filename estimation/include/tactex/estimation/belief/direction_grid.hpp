// A set of unit directions covering the sphere, with a triangulation over them, on which the
// shape belief is sampled and the scorer cuts sections. The triangles let the scorer treat a
// sampled surface as a closed mesh instead of loose points, so sparse grids are not optimistic.
#pragma once

#include <Eigen/Core>

namespace tactex::estimation {

class DirectionGrid {
 public:
  // Latitude rings (polar angle phi in (0, pi), `rings` of them, equally spaced) with
  // `azimuths` directions each (theta = 2 pi k / azimuths, shifted by half a step on odd
  // rings), plus the two poles. Throws std::invalid_argument when rings < 2 or azimuths < 4.
  static DirectionGrid latLong(int azimuths, int rings);

  [[nodiscard]] int size() const { return static_cast<int>(directions_.cols()); }
  [[nodiscard]] const Eigen::Matrix3Xd& directions() const { return directions_; }
  // Counter-clockwise seen from outside; indices into directions().
  [[nodiscard]] const Eigen::Matrix3Xi& triangles() const { return triangles_; }

 private:
  DirectionGrid(Eigen::Matrix3Xd directions, Eigen::Matrix3Xi triangles);
  Eigen::Matrix3Xd directions_;
  Eigen::Matrix3Xi triangles_;
};

}  // namespace tactex::estimation
