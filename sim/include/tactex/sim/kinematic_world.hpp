// The fast world for campaigns: the object follows no-slip rolling kinematics plus the slip
// model, integrated with SUNDIALS CVODE; contacts are found geometrically from the true mesh;
// the same TactileRenderer produces the maps. The robot side gets grasper(); only evaluation
// code gets oracle().
#pragma once

#include <memory>

#include <Eigen/Geometry>

#include "tactex/robot/roller_grasper.hpp"
#include "tactex/robot/triangle_mesh.hpp"
#include "tactex/sim/oracle.hpp"
#include "tactex/sim/world_config.hpp"

namespace tactex::sim {

class KinematicWorld {
 public:
  // Places the object in the grasp with the given hand <- object rotation, fingers closed on
  // it. Throws std::invalid_argument when the mesh is not a closed manifold or the object is
  // wider along the grasp axis than the gripper opens.
  KinematicWorld(const WorldConfig& config, robot::TriangleMesh object_mesh,
                 const Eigen::Quaterniond& object_in_hand);
  ~KinematicWorld();
  KinematicWorld(const KinematicWorld&) = delete;
  KinematicWorld& operator=(const KinematicWorld&) = delete;

  [[nodiscard]] robot::RollerGrasper& grasper();
  [[nodiscard]] const Oracle& oracle() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tactex::sim
