// The default-fidelity world: the roller grasper as a Simbody multibody (wrist, compliant
// prismatic fingers, pitch and roll joints, rollers with gel contact), the object as a free
// body with its mesh, gravity, friction, a support surface and a hole plate. The robot side
// gets grasper(); only evaluation code gets oracle().
#pragma once

#include <memory>

#include <Eigen/Geometry>

#include "tactex/robot/hole_contour.hpp"
#include "tactex/robot/roller_grasper.hpp"
#include "tactex/robot/triangle_mesh.hpp"
#include "tactex/sim/oracle.hpp"
#include "tactex/sim/world_config.hpp"

namespace tactex::sim {

class SimbodyWorld {
 public:
  // Places the object in the grasp with the given hand <- object rotation. The hole plate gets
  // `hole` cut at WorkCellLayout::plate_centre. Throws std::invalid_argument on a mesh that is
  // not a closed manifold or an object wider than the gripper opens.
  SimbodyWorld(const WorldConfig& config, robot::TriangleMesh object_mesh,
               const Eigen::Quaterniond& object_in_hand, const robot::HoleContour& hole);
  ~SimbodyWorld();
  SimbodyWorld(const SimbodyWorld&) = delete;
  SimbodyWorld& operator=(const SimbodyWorld&) = delete;

  [[nodiscard]] robot::RollerGrasper& grasper();
  [[nodiscard]] const Oracle& oracle() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tactex::sim
