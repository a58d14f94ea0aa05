// What the robot knows about its own gripper: geometry, joint limits, the tactile sensor's
// pixel layout, and the forward kinematics from joint readings to roller and pixel poses.
//
// Frames (all right-handed, metres, radians):
//  - Flange F: the arm's end, reported by the arm (SensorFrame::flange_pose, world <- F).
//  - Hand H = F * Rz(wrist). Origin at the grasp centre, midway between the two roller axes;
//    x is the grasp axis (left roller to right roller), z the approach axis pointing from the
//    grasp centre toward the wrist (up when the hand points down), y = z x x.
//  - Roller frame R_side (hand <- roller): origin on the roller axis at mid-length; y is the
//    roller axis, Rx(pitch) * y_H; x points from the roller axis toward the grasp centre
//    (-sign(side) * x_H); z = x cross y. The roll joint turns the roller shell about y, but the
//    tactile camera sits still in R, so a tactile map is always expressed in R.
//  - Tactile pixel (row, col): col runs along the roller axis, row around the circumference.
//    The pixel's ray leaves the roller axis at axial position y(col) and at angle phi(row)
//    from x toward z; the undeformed gel surface is at radius roller_radius along that ray and
//    a depth d means the object surface is at radius roller_radius - d.
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "tactex/robot/joints.hpp"

namespace tactex::robot {

struct TactileSensorGeometry {
  int cols = 64;                 // pixels along the roller axis (W)
  int rows = 32;                 // pixels around the circumference (H)
  double axial_length = 0.040;   // m of roller length the map covers, centred on the roller
  double arc_angle = 1.2;        // rad of circumference the map covers, centred on the contact
  double gel_thickness = 0.003;  // m; deeper indentation saturates here

  [[nodiscard]] int pixelCount() const { return cols * rows; }
  [[nodiscard]] double axialPosition(int col) const;  // y of the pixel ray in R, m
  [[nodiscard]] double arcAngle(int row) const;       // phi of the pixel ray in R, rad
};

struct JointLimits {
  double finger_min = -0.030;      // m (fully closed is reached before this)
  double finger_max = 0.010;       // m
  double pitch_min = -1.5708;      // rad
  double pitch_max = 1.5708;       // rad
  double wrist_rate_max = 3.1416;  // rad/s
  double pitch_rate_max = 1.5708;  // rad/s
  double roll_rate_max = 6.2832;   // rad/s
};

struct GripperModel {
  double roller_radius = 0.020;  // m
  double roller_length = 0.050;  // m
  double finger_offset = 0.045;  // m, |x| of a roller axis at finger position 0 (50 mm gap)
  JointLimits limits;
  TactileSensorGeometry sensor;

  // Throws std::invalid_argument naming the first field that is not physically meaningful.
  void validate() const;

  // Hand <- roller frame for the given joint readings.
  [[nodiscard]] Eigen::Isometry3d rollerFrame(Side side, const JointVector& joints) const;

  // World <- hand, from the flange pose and the wrist joint.
  [[nodiscard]] static Eigen::Isometry3d handFrame(const Eigen::Isometry3d& world_from_flange,
                                                   const JointVector& joints);

  // Unit roller axis in the hand frame for a pitch angle: Rx(pitch) * y.
  [[nodiscard]] static Eigen::Vector3d rollerAxis(double pitch);

  // The point of pixel (row, col) at indentation depth (m), in the roller frame.
  [[nodiscard]] Eigen::Vector3d pixelPoint(int row, int col, double depth) const;

  // Unit direction of pixel (row, col)'s ray in the roller frame (from the axis outward).
  [[nodiscard]] Eigen::Vector3d pixelRay(int row) const;

  // Distance between the two roller surfaces along the grasp axis (m); negative when closed.
  [[nodiscard]] double rollerGap(const JointVector& joints) const;

  // Object angular velocity under no-slip rolling relative to the flange (the arm), in
  // hand-frame axes, for joint readings `joints`, joint rates `rates` and contact
  // half-separation d (m, from the grasp centre to each contact). Rolling contributes
  // -(r / 2d) (roll_L + roll_R) about the mean roller axis; the wrist turns hand and object
  // together about z (pass rates.wrist = 0 for the motion relative to the hand). While the
  // object is free in the grasp, torsional friction makes it follow the mean pitch rate about
  // x; while it is pressed on a surface, pitching leaves it still (pitch_drags_object = false).
  [[nodiscard]] Eigen::Vector3d objectAngularVelocity(const JointVector& joints,
                                                      const JointRates& rates,
                                                      double half_separation,
                                                      bool pitch_drags_object) const;

  // The object's rotation relative to the hand between readings `before` and `after`, as a
  // rotation vector in hand-frame axes (rad), by the midpoint rule: the joint increments are
  // the rates over a unit interval, evaluated by objectAngularVelocity at the midpoint
  // configuration (second-order accurate when the pitch changes during the step). The wrist
  // does not enter. `roll_weights` (indexed by index(Side)) scale each roll increment by the
  // share of that roller's surface speed that turns the object: 1 for a contact on the grasp
  // axis.
  [[nodiscard]] Eigen::Vector3d objectRotationBetween(
      const JointVector& before, const JointVector& after, double half_separation,
      bool pitch_drags_object, const std::array<double, 2>& roll_weights = {1.0, 1.0}) const;
};

}  // namespace tactex::robot
