#include "tactex/sim/hole_generator.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "tactex/geometry/so3.hpp"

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
  const int bins = options.angle_bins;
  const double bin_width = projector.binWidth();
  const double sample_step = 2.0 * kPi / options.samples;
  Eigen::VectorXd radius(options.samples);
  for (int j = 0; j < options.samples; ++j) {
    // Every bin whose interval meets [theta_{j-1}, theta_{j+1}].
    const double centre = j * sample_step;
    const int first = static_cast<int>(std::ceil((centre - sample_step) / bin_width - 0.5));
    const int last = static_cast<int>(std::floor((centre + sample_step) / bin_width + 0.5));
    double widest = 0.0;
    for (int k = first; k <= last; ++k)
      widest = std::max(widest, outline[((k % bins) + bins) % bins]);
    radius[j] = widest + options.clearance;
  }
  return robot::HoleContour::fromUniformRadii(radius, options.clearance);
}

FitFamilyReport checkFitFamily(const geometry::TriangleMesh& mesh, const robot::HoleContour& hole,
                               const Eigen::Matrix3d& target_world_from_object,
                               const FitFamilyOptions& options) {
  InsertionErrorOptions measure;
  measure.angle_bins = options.angle_bins;
  InsertionErrorEvaluator evaluator(mesh, hole, measure);
  FitFamilyReport report;
  report.required_far_error = options.min_far_error + options.margin;
  report.target_score = evaluator.orientationScore(target_world_from_object);
  report.target_error = std::max(0.0, -report.target_score);

  const double bin_width = 2.0 * kPi / options.angle_bins;
  const int spin_bins = std::max(1, static_cast<int>(std::lround(options.spin_step / bin_width)));
  const Eigen::VectorXd& hole_radii = evaluator.holeRadii();
  PolarProjector& projector = evaluator.projector();
  Eigen::VectorXd outline;
  // The largest score among far orientations; each new one only needs to beat it, so its
  // scan stops as soon as it cannot.
  double best_far_score = -std::numeric_limits<double>::infinity();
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
      const double score = shiftedContourScore(hole_radii, outline, shift, best_far_score);
      if (score > best_far_score) {
        best_far_score = score;
        report.closest_far_orientation = orientation;
        report.closest_far_angle = angle;
        if (options.stop_at_first_fit && -score < report.required_far_error) {
          report.closest_far_error = std::max(0.0, -score);
          return report;
        }
      }
    }
  }
  report.closest_far_error = std::max(0.0, -best_far_score);
  return report;
}

}  // namespace tactex::sim
