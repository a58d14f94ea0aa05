#include "tactex/sim/hole_generator.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "tactex/geometry/so3.hpp"
#include "tactex/robot/polar_region.hpp"

namespace tactex::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Insertion-axis directions in the object frame: rings of equal polar angle, each ring with as
// many azimuths as keep neighbours about `step` apart.
std::vector<Eigen::Vector3d> tiltDirections(double step) {
  const int rings = std::max(2, static_cast<int>(std::ceil(kPi / step)));
  std::vector<Eigen::Vector3d> directions;
  for (int i = 0; i <= rings; ++i) {
    const double polar = kPi * i / rings;
    const int azimuths =
        std::max(1, static_cast<int>(std::ceil(2.0 * kPi * std::sin(polar) / step)));
    for (int j = 0; j < azimuths; ++j) {
      // Odd rings are offset by half a step so the grid has no aligned seams.
      const double azimuth = 2.0 * kPi * (j + 0.5 * (i % 2)) / azimuths;
      directions.emplace_back(std::sin(polar) * std::cos(azimuth),
                              std::sin(polar) * std::sin(azimuth), std::cos(polar));
    }
  }
  return directions;
}

// A far orientation and its score (hole minus outline at worst; higher misses less).
struct FarCandidate {
  double score;
  Eigen::Matrix3d orientation;
};

// The best far candidates in distinct basins: a new one within `separation` of a kept one
// replaces it only when it scores higher, so neighbouring grid points of one minimum take one
// place.
class FarBasins {
 public:
  FarBasins(int capacity, double separation) : capacity_(capacity), separation_(separation) {}

  // Scores at or below this cannot enter (so the scan may stop early below it).
  [[nodiscard]] double entryScore() const {
    if (capacity_ < 1) return std::numeric_limits<double>::infinity();  // none enters
    if (static_cast<int>(kept_.size()) < capacity_) return -std::numeric_limits<double>::infinity();
    return worst()->score;
  }

  void offer(double score, const Eigen::Matrix3d& orientation) {
    if (capacity_ < 1) return;
    for (FarCandidate& kept : kept_) {
      if (geometry::angularDistance(kept.orientation, orientation) < separation_) {
        if (score > kept.score) kept = {score, orientation};
        return;
      }
    }
    if (static_cast<int>(kept_.size()) < capacity_) {
      kept_.push_back({score, orientation});
    } else if (score > worst()->score) {
      *worst() = {score, orientation};
    }
  }

  [[nodiscard]] const std::vector<FarCandidate>& kept() const { return kept_; }

 private:
  [[nodiscard]] std::vector<FarCandidate>::const_iterator worst() const {
    return std::min_element(
        kept_.begin(), kept_.end(),
        [](const FarCandidate& a, const FarCandidate& b) { return a.score < b.score; });
  }
  [[nodiscard]] std::vector<FarCandidate>::iterator worst() {
    return std::min_element(
        kept_.begin(), kept_.end(),
        [](const FarCandidate& a, const FarCandidate& b) { return a.score < b.score; });
  }

  int capacity_;
  double separation_;
  std::vector<FarCandidate> kept_;
};

// Pattern search from `start` over small turns about the world axes, halving the step from
// `first_step` to `last_step`, accepting a turn only when it raises the score and keeps the
// orientation more than `family_angle` from the target. Counts its evaluations in `evaluated`.
FarCandidate refineFar(InsertionErrorEvaluator& evaluator, const FarCandidate& start,
                       const Eigen::Matrix3d& target, double family_angle, double first_step,
                       double last_step, int& evaluated) {
  FarCandidate best = start;
  for (double step = first_step; step >= last_step; step *= 0.5) {
    bool improved = true;
    while (improved) {
      improved = false;
      for (int axis = 0; axis < 3; ++axis) {
        for (const double sign : {1.0, -1.0}) {
          const Eigen::Matrix3d turned =
              Eigen::AngleAxisd(sign * step, Eigen::Vector3d::Unit(axis)).toRotationMatrix() *
              best.orientation;
          if (geometry::angularDistance(target, turned) <= family_angle) continue;
          ++evaluated;
          const double score = evaluator.orientationScore(turned);
          if (score > best.score) {
            best = {score, turned};
            improved = true;
          }
        }
      }
    }
  }
  return best;
}

}  // namespace

Eigen::Matrix3d orientationFromAxis(const Eigen::Vector3d& up, double spin) {
  const Eigen::Vector3d u = up.normalized();
  Eigen::Matrix3d align;
  if (u.z() < -1.0 + 1e-12) {
    align = Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  } else {
    align = Eigen::Quaterniond::FromTwoVectors(u, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  return Eigen::AngleAxisd(spin, Eigen::Vector3d::UnitZ()).toRotationMatrix() * align;
}

robot::HoleContour makeHole(const geometry::TriangleMesh& mesh,
                            const Eigen::Matrix3d& target_world_from_object,
                            const HoleOptions& options) {
  if (!(options.clearance > 0.0) || !std::isfinite(options.clearance)) {
    throw std::invalid_argument("makeHole: clearance " + std::to_string(options.clearance) +
                                " m, expected > 0");
  }
  if (options.samples < robot::HoleContour::kMinSamples) {
    throw std::invalid_argument("makeHole: " + std::to_string(options.samples) +
                                " samples, expected at least " +
                                std::to_string(robot::HoleContour::kMinSamples));
  }
  PolarProjector projector(mesh, options.angle_bins);
  Eigen::VectorXd outline;
  projector.outline(target_world_from_object, outline);
  // A bin's outermost point lies anywhere in its interval; the polygon through the bin centres
  // encloses every bin's arc once each centre takes the largest radius of its neighbours too.
  const int bins = options.angle_bins;
  Eigen::VectorXd enclosing(bins);
  for (int k = 0; k < bins; ++k) {
    enclosing[k] = std::max({outline[(k + bins - 1) % bins], outline[k], outline[(k + 1) % bins]});
  }
  return robot::HoleContour::fromUniformRadii(
      robot::dilatePolarRegion(enclosing, options.clearance, options.samples), options.clearance);
}

FitFamilyReport checkFitFamily(const geometry::TriangleMesh& mesh, const robot::HoleContour& hole,
                               const Eigen::Matrix3d& target_world_from_object,
                               const FitFamilyOptions& options) {
  InsertionErrorOptions measure;
  measure.angle_bins = options.angle_bins;
  FitFamilyReport report;
  report.required_far_error = options.min_far_error + options.margin;
  // An orientation errs by less than the required error exactly when its outline lies inside
  // the hole grown by it, so the far orientations are scored against the grown hole: a score
  // >= 0 is a far fit, and the search maximizes the score. The true errors come from the same
  // projections, against the hole itself.
  const robot::PolarRegion hole_region(hole.resampleUniform(options.angle_bins));
  InsertionErrorEvaluator evaluator(
      mesh,
      robot::HoleContour::fromUniformRadii(
          hole_region.grown(report.required_far_error, options.angle_bins), hole.clearance()),
      measure);
  Eigen::VectorXd true_outline;
  const auto errorAt = [&](const Eigen::Matrix3d& orientation) {
    evaluator.projector().outline(orientation, true_outline);
    return outlinePenetration(hole_region, true_outline);
  };
  report.target_error = errorAt(target_world_from_object);
  report.target_score = (hole_region.radii() - true_outline).minCoeff();

  const double bin_width = 2.0 * kPi / options.angle_bins;
  const int spin_bins = std::max(1, static_cast<int>(std::lround(options.spin_step / bin_width)));
  const Eigen::VectorXd& hole_radii = evaluator.holeRadii();
  PolarProjector& projector = evaluator.projector();
  Eigen::VectorXd outline;
  // The largest score among far orientations, and the best far ones in distinct basins; a new
  // orientation only needs to enter those, so its scan stops as soon as it cannot.
  double best_far_score = -std::numeric_limits<double>::infinity();
  FarBasins basins(options.refine_count, 2.0 * options.tilt_step);
  const Eigen::Vector3d target_up = target_world_from_object.transpose().col(2);
  const double cos_family = std::cos(options.family_angle);
  // Rings around the target's own axis: the near misses (just beyond the family angle) come
  // first, so a rejection is usually found within the first few rings.
  const Eigen::Matrix3d grid_to_object = orientationFromAxis(target_up, 0.0).transpose();
  for (const Eigen::Vector3d& ring_direction : tiltDirections(options.tilt_step)) {
    const Eigen::Vector3d up = grid_to_object * ring_direction;
    const Eigen::Matrix3d tilt = orientationFromAxis(up, 0.0);
    // The angle between orientations is at least the angle between their up axes, so a tilt
    // beyond the family angle makes every spin far; otherwise test each spin.
    const bool all_far = up.dot(target_up) < cos_family;
    projector.outline(tilt, outline);
    for (int shift = 0; shift < options.angle_bins; shift += spin_bins) {
      const Eigen::Matrix3d orientation =
          Eigen::AngleAxisd(shift * bin_width, Eigen::Vector3d::UnitZ()).toRotationMatrix() * tilt;
      const double angle = geometry::angularDistance(target_world_from_object, orientation);
      if (!all_far && angle <= options.family_angle) continue;
      ++report.orientations_checked;
      const double give_up = std::min(best_far_score, basins.entryScore());
      const double score = shiftedContourScore(hole_radii, outline, shift, give_up);
      if (score > give_up) basins.offer(score, orientation);
      if (score > best_far_score) {
        best_far_score = score;
        report.closest_far_orientation = orientation;
        report.closest_far_angle = angle;
        if (options.stop_at_first_fit && score >= 0.0) {
          report.closest_far_margin = -score;
          report.closest_far_error = errorAt(orientation);
          return report;
        }
      }
    }
  }
  // The grid found the basins; a local search finds how low each one goes.
  for (const FarCandidate& start : basins.kept()) {
    const FarCandidate refined =
        refineFar(evaluator, start, target_world_from_object, options.family_angle,
                  0.5 * options.tilt_step, options.refine_min_step, report.orientations_checked);
    if (refined.score > best_far_score) {
      best_far_score = refined.score;
      report.closest_far_orientation = refined.orientation;
      report.closest_far_angle =
          geometry::angularDistance(target_world_from_object, refined.orientation);
    }
  }
  report.closest_far_margin = -best_far_score;
  report.closest_far_error = errorAt(report.closest_far_orientation);
  return report;
}

}  // namespace tactex::sim
