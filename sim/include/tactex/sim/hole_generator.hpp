// Holes for the insertion task: the object's outline projected along the insertion axis in a
// target orientation, dilated radially by a clearance; and the check that such a hole admits
// one orientation family only (every orientation more than 20 degrees from the target jams,
// by at least min_far_error), so a mission must really know the shape to insert it.
// min_far_error is the success threshold itself (robot::kInsertionTolerance): an orientation
// that counts as inserted is always one of the target's family.
#pragma once

#include <Eigen/Core>

#include "tactex/geometry/triangle_mesh.hpp"
#include "tactex/robot/hole_contour.hpp"
#include "tactex/robot/insertion_tolerance.hpp"
#include "tactex/sim/insertion_error.hpp"

namespace tactex::sim {

struct HoleOptions {
  double clearance = 0.001;  // m, added to the outline's radius at every angle
  int samples = 360;         // hole contour samples, uniform in angle
  int angle_bins = 720;      // outline resolution (as in InsertionErrorOptions)
};

// r_hole(theta_j) = clearance + the largest outline radius over [theta_{j-1}, theta_{j+1}],
// so the contour, linear between samples, encloses the outline dilated by the clearance at
// every angle: the target orientation scores at least the clearance. The hole's centre is the
// object's origin (its volume centroid). Throws std::invalid_argument on a clearance <= 0 or
// fewer than HoleContour::kMinSamples samples.
[[nodiscard]] robot::HoleContour makeHole(const geometry::TriangleMesh& mesh,
                                          const Eigen::Matrix3d& target_world_from_object,
                                          const HoleOptions& options = {});

struct FitFamilyOptions {
  double family_angle = 0.3490658503988659;  // rad (20 degrees): the target's family
  // m, each far orientation must jam by this much: the error below which an insertion counts
  double min_far_error = robot::kInsertionTolerance;
  // Orientations checked: insertion-axis directions on latitude rings every tilt_step, times
  // turns about the axis every spin_step (rounded to whole outline bins).
  double tilt_step = 0.07853981633974483;  // rad (4.5 degrees)
  double spin_step = 0.04363323129985824;  // rad (2.5 degrees)
  // Grid orientations must jam by min_far_error + margin, so orientations between the grid
  // points do not sneak under min_far_error.
  double margin = 0.00025;  // m
  // Then the far grid orientations that miss least, in up to refine_count distinct basins
  // (more than two tilt steps apart), are each refined by a local search that stays beyond
  // family_angle: the margin alone does not cover a nearly symmetric object whose error grows
  // slowly away from a minimum between grid points, or just outside the family's edge.
  int refine_count = 8;
  double refine_min_step = 0.0017453292519943296;  // rad (0.1 degrees), the search's last step
  int angle_bins = 720;
  // Stop at the first far orientation that misses by less than min_far_error + margin (the
  // answer is then "not unique", and closest_far_error is that orientation's error).
  bool stop_at_first_fit = true;
};

struct FitFamilyReport {
  double target_error = 0.0;  // insertion error at the target (m)
  double target_score = 0.0;  // orientation score at the target (m)
  // Smallest error over the orientations beyond family_angle (m); see stop_at_first_fit.
  double closest_far_error = 0.0;
  Eigen::Matrix3d closest_far_orientation = Eigen::Matrix3d::Identity();
  double closest_far_angle = 0.0;   // its geodesic distance from the target (rad)
  int orientations_checked = 0;     // grid orientations and local-search evaluations
  double required_far_error = 0.0;  // min_far_error + margin
  [[nodiscard]] bool uniqueFamily() const {
    return target_error == 0.0 && closest_far_error >= required_far_error;
  }
};

// Evaluates the target and every grid orientation farther than family_angle from it, then
// refines the closest far ones (FitFamilyOptions::refine_count). Uses the fact that turning the
// object about the insertion axis turns its outline, so one projection per axis direction serves
// all turns.
[[nodiscard]] FitFamilyReport checkFitFamily(const geometry::TriangleMesh& mesh,
                                             const robot::HoleContour& hole,
                                             const Eigen::Matrix3d& target_world_from_object,
                                             const FitFamilyOptions& options = {});

// The rotation (world <- object) that turns object direction `up` onto world +z by the
// shortest arc (a half turn about x for up = -z), then turns by `spin` about world z.
[[nodiscard]] Eigen::Matrix3d orientationFromAxis(const Eigen::Vector3d& up, double spin);

}  // namespace tactex::sim
