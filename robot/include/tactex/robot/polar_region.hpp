// Plane regions bounded by a closed polar curve about the origin, given by radii sampled
// uniformly in angle: r_k at theta_k = 2 pi k / n, the boundary straight between neighbours.
// Holes and object outlines are such regions (hole_contour.hpp, sim/insertion_error.hpp); these
// are the two geometric questions an insertion asks of them: how far does a point stick out of a
// region, and what is the region grown by a margin (its Minkowski sum with a disk)?
//
// Growing a region star-shaped about the origin by a disk keeps it star-shaped about the origin
// (x = p + d in it gives t x = t p + t d in it for t in [0, 1]), so the grown region is again
// described exactly by its outermost crossing along each ray, and an outline lies inside it if
// and only if its radius stays below the grown radius at every angle.
#pragma once

#include <Eigen/Core>

namespace tactex::robot {

// The polar radii at theta_k = 2 pi k / samples of the region bounded by `radii` grown by
// `distance` in every direction. Throws std::invalid_argument for fewer than 3 radii, a radius
// that is not finite and >= 0, a distance that is not finite and >= 0, or samples < 3.
[[nodiscard]] Eigen::VectorXd dilatePolarRegion(const Eigen::VectorXd& radii, double distance,
                                                int samples);

// Euclidean distance from `point` to the region bounded by `radii` (0 inside or on it). The
// radii are not validated here (the callers' hot loops hold validated ones).
[[nodiscard]] double distanceToPolarRegion(const Eigen::VectorXd& radii,
                                           const Eigen::Vector2d& point);

}  // namespace tactex::robot
