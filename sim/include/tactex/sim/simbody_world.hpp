// The default-fidelity world: the roller grasper as a Simbody multibody (wrist, compliant
// prismatic fingers, pitch and roll joints, rollers with gel contact), the object as a free
// body with its mesh, gravity, friction, a support surface and a hole plate. The robot side
// gets grasper(); only evaluation code gets oracle().
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "tactex/geometry/triangle_mesh.hpp"
#include "tactex/robot/parameter_list.hpp"
#include "tactex/robot/roller_grasper.hpp"
#include "tactex/sim/oracle.hpp"
#include "tactex/sim/world_config.hpp"

namespace tactex::sim {

// Physical and numerical choices of the Simbody model (the README's "Simbody model choices"
// says why the defaults are what they are).
struct SimbodyWorldOptions {
  // Where the object's volume centroid sits in the hand frame at the start (m). Zero puts it
  // at the grasp centre; a negative z holds it lower, so more of it hangs below the rollers
  // (what an insertion needs).
  Eigen::Vector3d object_offset_in_hand = Eigen::Vector3d::Zero();
  // Height of the grasp centre above the support surface at the start (m); the hand starts
  // over the support surface's centre pointing down (hand z = world +z).
  double initial_hand_height = 0.1;

  double object_density = 1000.0;  // kg/m^3
  // "cylinder": each roller's gel is a finite cylinder of the roller's radius and length (the
  // real roller); "spheres": a row of spheres_per_roller spheres on its axis (the older stand-in).
  std::string roller_shape = "cylinder";
  int spheres_per_roller = 5;          // contact spheres per roller when roller_shape is "spheres"
  double gel_stiffness = 3.0e6;        // Pa per unit strain of the roller gel layer
  double gel_layer_thickness = 0.003;  // m, elastic-foundation layer of the object surface
  double fixture_stiffness = 3.0e7;    // Pa per unit strain, table and plate
  double dissipation = 5.0;            // s/m, Hunt-Crossley
  double roller_friction = 3.0;        // static = dynamic, gel on the object
  double fixture_friction = 0.8;       // static = dynamic, table and plate on the object
  double transition_velocity = 1e-3;   // m/s, Stribeck transition of the friction model

  double finger_stiffness = 600.0;  // N/m, spring toward the commanded finger setpoint
  double finger_damping = 8.0;      // N s/m
  double grip_squeeze = 0.005;      // m the initial setpoint lies inside first contact

  double accuracy = 1e-3;     // CPodes relative accuracy
  int max_bdf_order = 2;      // CPodes order limit, 1-5
  double settle_time = 0.15;  // s simulated in the constructor so the grasp is at rest

  // Every scalar field above with its unit, range and meaning (object_offset_in_hand, a
  // vector, is not listed).
  static const robot::ParameterList<SimbodyWorldOptions>& parameters();
  // Throws robot::InvalidParameter for the first listed field out of its range, for a
  // non-finite object_offset_in_hand, or for fixture_friction at or above twice
  // roller_friction (Simbody combines two surfaces' coefficients; the fixtures' own
  // coefficient that gives fixture_friction against the object exists only below that).
  void validate() const;
};

// One roller contact surface's contact with the object (a cylinder, or one sphere of a row),
// from Simbody's compliant contact resultant (the force at the patch's centre of pressure) and
// the relative velocity of the two bodies there. A patch of separate regions (a roller in a
// notch of the object) is one resultant, its slip read at the centre of pressure. Truth for
// evaluation and tests, like the oracle: nothing a robot measures.
struct RollerContact {
  robot::Side side = robot::Side::kLeft;
  int sphere = 0;  // 0 .. spheres_per_roller - 1 along +y; 0 for a cylinder roller
  Eigen::Vector3d point = Eigen::Vector3d::Zero();       // hand frame, m
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();      // hand frame, from the roller outward
  double normal_force = 0.0;                             // N, on the object, along -normal
  double tangential_force = 0.0;                         // N, on the object
  Eigen::Vector3d tangential = Eigen::Vector3d::Zero();  // hand frame, N, on the object
  // Tangential velocity of the roller's surface minus the object's at the point, hand frame.
  Eigen::Vector3d slip = Eigen::Vector3d::Zero();  // m/s
};

class SimbodyWorld {
 public:
  // Places the object in the grasp with the given hand <- object rotation. The table and the
  // hole plate (with its hole) are config.cell's support surface and plate. Throws
  // std::invalid_argument on a mesh that is not a closed manifold, an object wider than the
  // gripper opens, or a work cell without a support surface or a plate.
  SimbodyWorld(const WorldConfig& config, geometry::TriangleMesh object_mesh,
               const Eigen::Quaterniond& object_in_hand);
  SimbodyWorld(const WorldConfig& config, geometry::TriangleMesh object_mesh,
               const Eigen::Quaterniond& object_in_hand, const SimbodyWorldOptions& options);
  ~SimbodyWorld();
  SimbodyWorld(const SimbodyWorld&) = delete;
  SimbodyWorld& operator=(const SimbodyWorld&) = delete;

  [[nodiscard]] robot::RollerGrasper& grasper();
  [[nodiscard]] const Oracle& oracle() const;

  // The roller contacts of the latest state (evaluation and tests only).
  [[nodiscard]] std::vector<RollerContact> rollerContacts() const;

  // Seconds simulated since the grasp settled (the time stamp of the newest reading).
  [[nodiscard]] double simulatedTime() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tactex::sim
