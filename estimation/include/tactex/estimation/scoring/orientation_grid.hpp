// The candidate orientations the scorer evaluates: every combination of a tilt (which object
// direction points along the insertion axis, world z) and a rotation about the insertion axis.
//
// Orientation (t, j) = Rz(2 pi j / axialCount()) * tilt(t), a world <- object rotation; the
// object's centre stays on the hole axis. Splitting the three rotational degrees of freedom
// this way is what makes scoring fast: a rotation about world z only turns the projected
// contours, so they are computed once per tilt. It is also the Hopf decomposition of SO(3):
// tilt directions spread evenly on the sphere combined with evenly spaced axial angles give a
// near-uniform grid of rotations.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace tactex::estimation {

// The angles that name one orientation (radians).
struct OrientationAngles {
  double tilt_polar = 0.0;    // angle between the insertion axis and the object's +z axis
  double tilt_azimuth = 0.0;  // azimuth of the insertion axis about the object's z axis
  double axial = 0.0;         // rotation about the insertion axis (world z)
};

class OrientationGrid {
 public:
  // Tilt directions on latitude rings every `tilt_step_deg` degrees of polar angle (0 and 180
  // included), each ring with about 360 sin(polar) / tilt_step_deg evenly spaced azimuths,
  // combined with axial rotations every `axial_step_deg`. The default is the grid:
  // 9 degree tilts (about 500 of them) times 5 degree axial steps (72). Throws
  // std::invalid_argument unless 180 / tilt_step_deg and 360 / axial_step_deg are whole
  // numbers (within 1e-9).
  static OrientationGrid tiltGrid(double tilt_step_deg = 9.0, double axial_step_deg = 5.0);

  // A near-uniform grid of SO(3) at about `resolution_deg` spacing: Fibonacci-lattice tilt
  // directions (about 4 pi / resolution^2, mirrored so that each has its opposite) times
  // axial rotations every `axial_step_deg` (which must divide 360). Throws
  // std::invalid_argument for a resolution outside (0, 90] degrees.
  static OrientationGrid nearUniform(double resolution_deg, double axial_step_deg);

  // Any tilts (world <- object rotations), combined with `axial_count` axial rotations.
  // Throws std::invalid_argument for no tilts, a matrix that is not a rotation (1e-9), or
  // axial_count < 1.
  static OrientationGrid fromTilts(std::vector<Eigen::Matrix3d> tilts, int axial_count);

  [[nodiscard]] int tiltCount() const { return static_cast<int>(tilts_.size()); }
  [[nodiscard]] int axialCount() const { return axial_count_; }
  [[nodiscard]] int size() const { return tiltCount() * axial_count_; }

  [[nodiscard]] int index(int tilt, int axial) const { return tilt * axial_count_ + axial; }
  [[nodiscard]] int tiltOf(int orientation) const { return orientation / axial_count_; }
  [[nodiscard]] int axialOf(int orientation) const { return orientation % axial_count_; }

  [[nodiscard]] const Eigen::Matrix3d& tilt(int t) const { return tilts_.at(t); }
  [[nodiscard]] double axialAngle(int axial) const;
  // World <- object rotation of an orientation index; throws std::out_of_range.
  [[nodiscard]] Eigen::Matrix3d rotation(int orientation) const;
  [[nodiscard]] Eigen::Quaterniond quaternion(int orientation) const;
  [[nodiscard]] OrientationAngles angles(int orientation) const;

  // Index of the tilt whose rotation is Rx(pi) * tilt(t) (the object turned upside down,
  // which mirrors every projected contour: theta -> -theta), or -1 if the grid lacks it.
  [[nodiscard]] int mirrorTilt(int t) const { return mirror_.at(t); }

 private:
  OrientationGrid(std::vector<Eigen::Matrix3d> tilts, int axial_count);
  std::vector<Eigen::Matrix3d> tilts_;
  std::vector<int> mirror_;
  int axial_count_;
};

// The tilt rotation for an insertion-axis direction given in the object frame: the smallest
// rotation taking `axis_in_object` to world +z for the upper hemisphere, and Rx(pi) times the
// tilt of the opposite direction for the lower one (so opposite tilts are exact mirrors).
[[nodiscard]] Eigen::Matrix3d tiltForAxis(const Eigen::Vector3d& axis_in_object);

}  // namespace tactex::estimation
