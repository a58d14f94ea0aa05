// ORACLE sensing mode, for comparisons with the paper only: the paper's GP was fed the true
// surface points of each explored slab instead of reconstructed tactile data. This reads the
// true mesh and pose from an Oracle, so only evaluation code may use it; the deployable
// pipeline reconstructs from tactile frames instead.
#pragma once

#include <Eigen/Core>
#include <random>

#include "tactex/robot/gripper_model.hpp"
#include "tactex/robot/joints.hpp"
#include "tactex/sim/oracle.hpp"

namespace tactex::sim {

// A slab of the object, in the object frame: the points p with |normal . p - centre| <=
// half_width.
struct OracleSlab {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit
  double centre = 0.0;                                // m
  double half_width = 0.0;                            // m
};

// The slab one roll revolution explores from the current grasp: the object turns about the
// mean roller axis, and the sensors see the band of it within their axial coverage
// (TactileSensorGeometry::axial_length, centred on the rollers). Uses the oracle's true
// hand <- object pose.
[[nodiscard]] OracleSlab oracleExploredSlab(const Oracle& oracle, const robot::GripperModel& model,
                                            const robot::JointVector& joints);

// `count` true surface points (object frame) inside the slab, uniform by area over the part
// of the true mesh the slab cuts out. Throws std::invalid_argument when count < 1, the slab is
// malformed, or the slab misses the object.
[[nodiscard]] Eigen::Matrix3Xd oracleSlabSurfacePoints(const Oracle& oracle, const OracleSlab& slab,
                                                       int count, std::mt19937_64& rng);

}  // namespace tactex::sim
