// Plane regions bounded by a closed polar curve about the origin, given by radii sampled
// uniformly in angle: r_k at theta_k = 2 pi k / n, the boundary straight between neighbours.
// Holes and object outlines are such regions (hole_contour.hpp, sim/insertion_error.hpp); these
// are the two geometric questions an insertion asks of them: how far does a point stick out of a
// region, and what is the region grown by a margin (its Minkowski sum with a disc)?
//
// Growing a region star-shaped about the origin by a disc keeps it star-shaped about the origin
// (x = p + d in it gives t x = t p + t d in it for t in [0, 1]), so the grown region is again
// described exactly by its outermost crossing along each ray, and an outline lies inside it if
// and only if its radius stays below the grown radius at every angle.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace tactex::robot {

class PolarRegion {
 public:
  // Throws std::invalid_argument for fewer than 3 radii or a radius that is not finite and
  // >= 0, naming it.
  explicit PolarRegion(Eigen::VectorXd radii);

  // Euclidean distance from `point` to the region (0 inside or on its boundary).
  [[nodiscard]] double distanceTo(const Eigen::Vector2d& point) const;
  // Where the ray at `angle` leaves the boundary.
  [[nodiscard]] double radiusAlong(double angle) const;
  // The polar radii at theta_k = 2 pi k / samples of the region grown by `distance` in every
  // direction. Throws std::invalid_argument for a distance that is not finite and >= 0 or
  // fewer than 3 samples.
  [[nodiscard]] Eigen::VectorXd grown(double distance, int samples) const;

  [[nodiscard]] const Eigen::VectorXd& radii() const { return radii_; }

 private:
  [[nodiscard]] const Eigen::Vector2d& vertex(int k) const;

  Eigen::VectorXd radii_;
  std::vector<Eigen::Vector2d> vertices_;
  double step_;
};

// PolarRegion(radii).grown(distance, samples).
[[nodiscard]] Eigen::VectorXd dilatePolarRegion(const Eigen::VectorXd& radii, double distance,
                                                int samples);

}  // namespace tactex::robot
