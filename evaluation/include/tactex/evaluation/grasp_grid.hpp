// The paper's initial grasps as the simulated worlds take them: 72 per object, a 12 x 6 grid
// over the two angles of the first explored section's axis (estimation::initialSections), and
// evenly spread subsets of it for runs that cannot afford all 72.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace tactex::evaluation {

// How many initial grasps the grid holds (72).
[[nodiscard]] int graspGridSize();

// Hand <- object of initial grasp k: the section of estimation::initialSections()[k] under the
// rollers at zero pitch. Throws std::out_of_range naming k and the valid range.
[[nodiscard]] Eigen::Quaterniond initialGraspInHand(int k);

// The section axis of grasp k in the object frame (unit), the direction its polar and
// azimuth angles describe. Throws like initialGraspInHand.
[[nodiscard]] Eigen::Vector3d graspSectionAxis(int k);

// `count` grasp indices (1..72) spread evenly over the grid: greedy farthest-point order from
// grasp 0, each next grasp the one whose section plane is farthest (angle between the axes'
// lines) from those already taken; among equally far ones, the farthest by signed axis, then
// the lowest index. Axes v and -v cut the same section (rolled the other way), so the first 36
// are 36 different sections and the rest their reversed twins. Deterministic, and every subset
// is a prefix of the next larger one. Throws std::invalid_argument for a count out of range.
[[nodiscard]] std::vector<int> evenGraspSubset(int count);

}  // namespace tactex::evaluation
