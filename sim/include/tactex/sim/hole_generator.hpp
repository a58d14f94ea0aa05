// Holes for the insertion task: the object's outline projected along the insertion axis in a
// target orientation, grown by a clearance in every direction; and the check that such a hole
// admits one orientation family only (every orientation more than 20 degrees from the target jams,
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
  double clearance = 0.001;  // m, the gap between the outline and the hole's edge everywhere
  int samples = 360;         // hole contour samples, uniform in angle
  int angle_bins = 720;      // outline resolution (as in InsertionErrorOptions)
};

// The outline in the target orientation (each bin's largest radius over its neighbours too, so
// the polygon through the bin centres encloses it) grown by the clearance in every direction,
// as a machinist cuts a hole for a part: the target orientation errs by 0 and scores at least
// the clearance, and an arm's slot is as much wider than the arm as its end is longer. The
// hole's centre is the object's origin (its volume centroid). Throws std::invalid_argument on a
// clearance <= 0 or fewer than HoleContour::kMinSamples samples.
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
  // The insertion error of the far orientation that comes closest to fitting (m); see
  // stop_at_first_fit.
  double closest_far_error = 0.0;
  // How far (radially) the closest far orientation's outline sticks out of the hole grown by
  // required_far_error (m): > 0 means every far orientation errs by at least that much.
  double closest_far_margin = 0.0;
  Eigen::Matrix3d closest_far_orientation = Eigen::Matrix3d::Identity();
  double closest_far_angle = 0.0;   // its geodesic distance from the target (rad)
  int orientations_checked = 0;     // grid orientations and local-search evaluations
  double required_far_error = 0.0;  // min_far_error + margin
  [[nodiscard]] bool uniqueFamily() const {
    return target_error == 0.0 && closest_far_margin > 0.0;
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
