// A closed-form test scene for the reconstruction: an ellipsoid held between the rollers and
// rolled about the hand's y axis, with the tactile depth of every pixel computed exactly
// (ray-ellipsoid intersection), the fingers following the ellipsoid's extent, and a
// configurable share of the commanded roll lost to slip. Independent of the simulator, so the
// estimator is checked against geometry written out here.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "tactex/estimation/reconstruction/tactile_patch.hpp"
#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/sensor_frame.hpp"

namespace tactex::test {

// Both rollers' patches in one cloud (hand frame), the way registration takes them.
struct StackedPatches {
  Eigen::Matrix3Xd points{3, 0};
  Eigen::Matrix3Xd normals{3, 0};

  void append(const estimation::TactilePatch& patch) {
    const Eigen::Index n = points.cols();
    points.conservativeResize(3, n + patch.count);
    normals.conservativeResize(3, n + patch.count);
    points.rightCols(patch.count) = patch.pointView();
    normals.rightCols(patch.count) = patch.normalView();
  }
};

struct Ellipsoid {
  Eigen::Vector3d semi_axes{0.024, 0.018, 0.015};  // m, in the object frame

  // Smallest t >= 0 with origin + t dir on the surface (object frame), or -1.
  [[nodiscard]] double firstHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir) const {
    const Eigen::Vector3d a = origin.cwiseQuotient(semi_axes);
    const Eigen::Vector3d b = dir.cwiseQuotient(semi_axes);
    const double qa = b.squaredNorm();
    const double qb = 2.0 * a.dot(b);
    const double qc = a.squaredNorm() - 1.0;
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc < 0.0) return -1.0;
    const double t = (-qb - std::sqrt(disc)) / (2.0 * qa);
    return t >= 0.0 ? t : -1.0;
  }

  // Extent of the ellipsoid along unit direction n of the object frame (support function).
  [[nodiscard]] double support(const Eigen::Vector3d& n) const {
    return std::sqrt(n.cwiseProduct(semi_axes).squaredNorm());
  }

  // First-order signed distance of an object-frame point to the surface.
  [[nodiscard]] double signedDistance(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d q = p.cwiseQuotient(semi_axes);
    const double f = q.squaredNorm() - 1.0;
    const double gradient = 2.0 * p.cwiseQuotient(semi_axes.cwiseProduct(semi_axes)).norm();
    return f / gradient;
  }
};

struct ScanSettings {
  double indentation = 0.0012;     // m the object sinks into each gel
  double roll_step = 0.012;        // rad of commanded roll per frame, both rollers
  double slip = 0.1;               // share of the commanded roll the object does not follow
  double depth_noise = 0.0;        // m
  double turn = 2.0 * M_PI + 0.3;  // rad the object actually turns
  double frame_period = 0.01;      // s
  Eigen::Quaterniond initial{1.0, 0.0, 0.0, 0.0};  // hand <- object at the start
};

struct SyntheticScan {
  std::vector<robot::SensorFrame> frames;
  std::vector<Eigen::Isometry3d> object_in_hand;  // ground truth per frame
};

inline void renderMap(const robot::GripperModel& model, robot::Side side,
                      const robot::JointVector& joints, const Ellipsoid& object,
                      const Eigen::Isometry3d& hand_from_object, double noise, std::mt19937_64& rng,
                      robot::TactileMap& map) {
  map.resize(model.sensor.rows, model.sensor.cols);
  const Eigen::Isometry3d object_from_roller =
      hand_from_object.inverse() * model.rollerFrame(side, joints);
  std::normal_distribution<double> gauss(0.0, noise);
  for (int row = 0; row < model.sensor.rows; ++row) {
    const Eigen::Vector3d dir = object_from_roller.linear() * model.pixelRay(row);
    for (int col = 0; col < model.sensor.cols; ++col) {
      const Eigen::Vector3d origin =
          object_from_roller * Eigen::Vector3d(0.0, model.sensor.axialPosition(col), 0.0);
      const double t = object.firstHit(origin, dir);
      if (t < 0.0 || t >= model.roller_radius) continue;
      double depth = model.roller_radius - t;
      if (noise > 0.0) depth += gauss(rng);
      depth = std::clamp(depth, 0.0, model.sensor.gel_thickness);
      map.depth(row, col) = static_cast<float>(depth);
      map.valid(row, col) = 1;
    }
  }
}

// Rolls the ellipsoid (centred at the grasp centre) about hand y until it has turned
// settings.turn, one frame per roll step.
inline SyntheticScan rollEllipsoid(const robot::GripperModel& model, const Ellipsoid& object,
                                   const ScanSettings& settings, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  SyntheticScan scan;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = settings.initial.normalized().toRotationMatrix();
  robot::JointVector joints = robot::JointVector::Zero();
  double turned = 0.0;
  for (int k = 0; turned <= settings.turn; ++k) {
    // Fingers follow the extent along the grasp axis so each gel is pressed by `indentation`.
    for (robot::Side side : robot::kBothSides) {
      const Eigen::Vector3d outward =
          pose.linear().transpose() * Eigen::Vector3d(robot::sign(side), 0.0, 0.0);
      const double extent = object.support(outward);
      joints[robot::fingerJoint(side)] =
          extent + model.roller_radius - settings.indentation - model.finger_offset;
    }
    robot::SensorFrame frame;
    frame.time = k * settings.frame_period;
    frame.joints = joints;
    for (robot::Side side : robot::kBothSides) {
      renderMap(model, side, joints, object, pose, settings.depth_noise, rng,
                frame.tactile[robot::index(side)]);
    }
    scan.frames.push_back(frame);
    scan.object_in_hand.push_back(pose);

    // Rolling: both rollers by roll_step; the object follows (1 - slip) of the no-slip rate
    // for the current contact half-separation (mean extent along the grasp axis).
    const double half_separation =
        0.5 * (joints[robot::kLeftFinger] + joints[robot::kRightFinger]) + model.finger_offset -
        model.roller_radius + settings.indentation;
    const double omega = -(1.0 - settings.slip) * model.roller_radius / (2.0 * half_separation) *
                         (2.0 * settings.roll_step);
    joints[robot::kLeftRoll] += settings.roll_step;
    joints[robot::kRightRoll] += settings.roll_step;
    pose.linear() =
        Eigen::AngleAxisd(omega, Eigen::Vector3d::UnitY()).toRotationMatrix() * pose.linear();
    turned += std::abs(omega);
  }
  return scan;
}

// Angle of the rotation between two hand <- object poses' changes from their starts (rad):
// how far the estimated rotation since the start is from the true one.
inline double rotationDrift(const Eigen::Isometry3d& estimated_start,
                            const Eigen::Isometry3d& estimated_end,
                            const Eigen::Isometry3d& true_start,
                            const Eigen::Isometry3d& true_end) {
  const Eigen::Matrix3d estimated = estimated_end.linear() * estimated_start.linear().transpose();
  const Eigen::Matrix3d truth = true_end.linear() * true_start.linear().transpose();
  return Eigen::AngleAxisd(estimated.transpose() * truth).angle();
}

}  // namespace tactex::test
