// The hole the object must go through, as the robot is given it: a closed contour in polar
// form r_hole(theta) about the hole's centre, in the plane of the hole plate, with the
// insertion axis along the plate normal (world -z in the default work cell).
//
// File format (text, '#' starts a comment, one record per line):
//   tactex-hole 1                 first line: magic and version
//   clearance 0.001               optional: dilation the hole was made with (m)
//   theta r                       then at least 16 samples: polar angle (rad) and radius (m),
//   ...                           theta strictly increasing within one turn
// The contour is closed by joining the last sample to the first. A polar contour with strictly
// increasing angles is star-shaped about the centre by construction.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace tactex::robot {

class HoleContour {
 public:
  static constexpr int kMinSamples = 16;

  // Throws std::invalid_argument naming the sample and what was expected: fewer than 16
  // samples, a non-finite or non-positive radius, angles not strictly increasing, spanning a
  // full turn or more, or leaving a gap wider than a quarter turn (not closed).
  HoleContour(std::vector<double> theta, std::vector<double> radius, double clearance = 0.0);

  // Uniform samples r(2 pi k / n), k = 0..n-1.
  static HoleContour fromUniformRadii(const Eigen::VectorXd& radius, double clearance = 0.0);

  // A circle, the simplest hole.
  static HoleContour circle(double radius, int samples = 360);

  [[nodiscard]] const std::vector<double>& theta() const { return theta_; }
  [[nodiscard]] const std::vector<double>& radius() const { return radius_; }
  [[nodiscard]] double clearance() const { return clearance_; }
  [[nodiscard]] int size() const { return static_cast<int>(theta_.size()); }

  // Radius at any angle, linear in angle between samples, wrapping around the turn.
  [[nodiscard]] double radiusAt(double theta) const;

  // r at theta_k = 2 pi k / n, k = 0..n-1 (what the scorer compares against).
  [[nodiscard]] Eigen::VectorXd resampleUniform(int n) const;

 private:
  std::vector<double> theta_;
  std::vector<double> radius_;
  double clearance_;
};

// Reads a hole file; errors name the file and line.
HoleContour readHoleFile(const std::string& path);
HoleContour parseHoleText(const std::string& text, const std::string& source_name);
void writeHoleFile(const std::string& path, const HoleContour& hole);

}  // namespace tactex::robot
