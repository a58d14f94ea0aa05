// The fast world for campaigns: the object follows no-slip rolling kinematics plus the slip
// model, integrated with SUNDIALS CVODE; contacts are found geometrically from the true mesh;
// the same TactileRenderer produces the maps. The robot side gets grasper(); only evaluation
// code gets oracle().
//
// Model (all documented choices of the kinematic mode):
//  - The object turns about its volume centroid, which stays centred between the rollers (the
//    fingers follow it symmetrically) and hangs `hang_below_axes` below the plane of the roller
//    axes, held there by the wedge between the two cylinders.
//  - Each roller sits where its gel is indented by `gel_indentation` at the object's support
//    point (the finger springs' preload); the finger readings follow from that geometry.
//  - The angular velocity is GripperModel::objectAngularVelocity with d from the two support
//    points and each roll rate weighted by the cosine of its contact's angle on the roller
//    circle (no slip at both contacts, fingers free along the grasp axis: only the roller
//    surface velocity across that axis turns the object; this matters while a box's corner
//    passes and the contact leaves the grasp axis); its rolling part is scaled by the
//    transmitted share 1 - slip.fraction + noise, drawn per step. The hand's own wrist
//    rotation carries the object with the hand.
//  - That is the model the estimator assumes. The configurable mismatch (WorldConfig, all off
//    by default) departs from it: each contact's slip varies with the gel's stiffness under it
//    (slip.variation), the rolling part is scaled by 1 + slip.rolling_ratio_error, the centroid
//    oscillates along the roller axes as the object turns (axial_wobble), the revolute readings
//    get extra noise (revolute_encoder_noise_sigma) and a roller's map can come back empty
//    (contact_dropout). Its draws come from a stream of their own seeded from the seed.
//  - Lowering the object onto the support surface pushes it up in the hand (toward the axes
//    plane), which wedges the rollers apart: the finger readings widen. While pressed, pitch
//    changes leave the object still. Pushing further than `max_press_travel` stops the arm.
//  - Opening a finger beyond its contact position releases the object; the kinematic mode has
//    no free flight, so a released object stays where it was let go.
#pragma once

#include <Eigen/Geometry>
#include <memory>

#include "tactex/geometry/triangle_mesh.hpp"
#include "tactex/robot/parameter_list.hpp"
#include "tactex/robot/roller_grasper.hpp"
#include "tactex/sim/oracle.hpp"
#include "tactex/sim/world_config.hpp"

namespace tactex::sim {

struct KinematicOptions {
  double gel_indentation = 0.0008;     // m, gel compression at each contact while gripped
  double hang_below_axes = 0.005;      // m, object centroid below the roller axes plane
  double max_press_travel = 0.005;     // m, how far the surface can push the object up
  double initial_squeeze = 0.005;      // m, finger setpoints start this far inside the contact
  double max_flange_speed = 0.5;       // m/s, limit of commandFlangeTwist's linear part
  double max_flange_rate = 3.1416;     // rad/s, limit of its angular part
  double initial_clearance = 0.05;     // m, from the object's lowest point down to the surface
  double integrator_tolerance = 1e-8;  // CVODE relative tolerance (absolute: 1e-3 of it)

  // Every field above with its unit, range and meaning.
  static const robot::ParameterList<KinematicOptions>& parameters();
  // Throws robot::InvalidParameter for the first field out of its range. That gel_indentation
  // stays within the gripper's gel layer is checked by the world, which knows the gripper.
  void validate() const;
};

class KinematicWorld {
 public:
  // Places the object in the grasp with the given hand <- object rotation, fingers closed on
  // it, the hand pointing down above the support surface's centre. Throws
  // std::invalid_argument when the mesh is not a closed manifold, a setting is out of range,
  // the work cell has no support surface, or the object is wider along the grasp axis than
  // the gripper opens.
  KinematicWorld(const WorldConfig& config, geometry::TriangleMesh object_mesh,
                 const Eigen::Quaterniond& object_in_hand);
  KinematicWorld(const WorldConfig& config, const KinematicOptions& options,
                 geometry::TriangleMesh object_mesh, const Eigen::Quaterniond& object_in_hand);
  ~KinematicWorld();
  KinematicWorld(const KinematicWorld&) = delete;
  KinematicWorld& operator=(const KinematicWorld&) = delete;

  [[nodiscard]] robot::RollerGrasper& grasper();
  [[nodiscard]] const Oracle& oracle() const;

  // Evaluation only (a re-grasp between campaign trials): puts the object back in the grasp
  // with a new hand <- object rotation, fingers closed on it, joints and hand pose kept.
  // Throws like the constructor; on failure the world is unchanged.
  void setObjectInHand(const Eigen::Quaterniond& object_in_hand);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tactex::sim
