// The kinematic world: rolling kinematics through CVODE, contacts from the cylinder support of
// the true mesh, the surface press as a wedge, and two separate views of one simulation: the
// robot's RollerGrasper and the evaluation's Oracle.
#include "tactex/sim/kinematic_world.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

#include "kinematic_attitude.hpp"
#include "kinematic_commands.hpp"
#include "kinematic_mismatch.hpp"
#include "kinematic_support.hpp"
#include "tactex/sim/tactile_renderer.hpp"

namespace tactex::sim {

const robot::ParameterList<KinematicOptions>& KinematicOptions::parameters() {
  using robot::ValueRange;
  using O = KinematicOptions;
  static const robot::ParameterList<O> list = [] {
    robot::ParameterList<O> built("KinematicOptions");
    built
        .real("gel_indentation", &O::gel_indentation, "m", ValueRange::atLeast(1e-6),
              "gel compression at each contact while gripped, at most the gel thickness")
        .real("hang_below_axes", &O::hang_below_axes, "m", ValueRange::nonNegative(),
              "how far the object's centroid hangs below the plane of the roller axes")
        .real("max_press_travel", &O::max_press_travel, "m", ValueRange::nonNegative(),
              "how far the support surface can push the object up in the hand")
        .real("initial_squeeze", &O::initial_squeeze, "m", ValueRange::nonNegative(),
              "how far inside the contact the finger setpoints start")
        .real("max_flange_speed", &O::max_flange_speed, "m/s", ValueRange::closed(1e-6, 10.0),
              "limit of the flange twist's linear part")
        .real("max_flange_rate", &O::max_flange_rate, "rad/s", ValueRange::closed(1e-6, 100.0),
              "limit of the flange twist's angular part")
        .real("initial_clearance", &O::initial_clearance, "m", ValueRange::nonNegative(),
              "height of the object's lowest point above the support surface at the start")
        .real("integrator_tolerance", &O::integrator_tolerance, "", ValueRange::closed(1e-14, 1e-3),
              "CVODE's relative tolerance (the absolute one is 1e-3 of it)");
    return built;
  }();
  return list;
}

void KinematicOptions::validate() const {
  parameters().validate(*this);
}

namespace {

using robot::JointVector;
using robot::Side;

// The object's angular velocity in the hand during one step: the roller axes follow the pitch
// joints, the rolling part is scaled by the transmitted share.
struct RollingField final : kinematic::AngularVelocityField {
  const robot::GripperModel* model = nullptr;
  JointVector joints = JointVector::Zero();  // at the start of the step
  robot::JointRates rolling;                 // roll rates only
  robot::JointRates pitching;                // effective pitch rates only
  double transmitted = 1.0;
  double half_separation = 1.0;
  bool pitch_drags = true;

  [[nodiscard]] Eigen::Vector3d at(double elapsed) const override {
    JointVector now = joints;
    now[robot::kLeftPitch] += pitching.pitch[0] * elapsed;
    now[robot::kRightPitch] += pitching.pitch[1] * elapsed;
    Eigen::Vector3d omega =
        transmitted * model->objectAngularVelocity(now, rolling, half_separation, false);
    if (pitch_drags) omega += model->objectAngularVelocity(now, pitching, half_separation, true);
    return omega;
  }
};

// Where the object sits in the grasp and where the fingers are for it.
struct Grip {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // object centroid in the hand
  double finger = 0.0;                                 // both finger joints, m
  std::array<Eigen::Vector3d, 2> contacts;             // hand frame
  // Cosine of each contact's angle on its roller circle, seen from the axis (1 on the grasp
  // axis). The roller surface moves along its circle's tangent, so only this share of its
  // speed is perpendicular to the grasp axis, the component the grasp turns into object
  // rotation (the component along the axis is taken up by the finger, which follows the
  // object).
  std::array<double, 2> across_share{1.0, 1.0};
  [[nodiscard]] double halfSeparation() const { return 0.5 * (contacts[1].x() - contacts[0].x()); }
};

class Simulation {
 public:
  Simulation(const WorldConfig& config, const KinematicOptions& options,
             geometry::TriangleMesh mesh, const Eigen::Quaterniond& object_in_hand);

  void place(const Eigen::Quaterniond& object_in_hand);
  const robot::SensorFrame& step(double dt);

  const WorldConfig& config() const { return config_; }
  const robot::SensorFrame& latest() const { return latest_; }
  const geometry::TriangleMesh& mesh() const { return mesh_; }
  Eigen::Isometry3d handFromObject() const;
  Eigen::Isometry3d worldFromObject() const;

  kinematic::Commands& commands() { return commands_; }
  const kinematic::Commands& commands() const { return commands_; }

 private:
  Eigen::Isometry3d worldFromHand() const {
    return robot::GripperModel::handFrame(world_from_flange_, joints_);
  }
  Grip grip(const Eigen::Quaterniond& rotation, Eigen::Vector3d position,
            const JointVector& joints) const;
  double lowestPoint(const Eigen::Isometry3d& world_from_object, Eigen::Vector2d& where) const;
  double surfacePush(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& free_position);
  void substep(double h);
  void advanceJoints(double h, robot::JointRates& effective);
  void advanceFlange(double h);
  void updateGrip(const Eigen::Quaterniond& rotation);
  void record();

  WorldConfig config_;
  KinematicOptions options_;
  geometry::TriangleMesh mesh_;
  TactileRenderer renderer_;
  kinematic::SupportFinder support_;
  // Per side, the object-frame point where the roller last touched: a search hint for grip().
  mutable std::array<std::optional<Eigen::Vector3d>, 2> last_contact_;
  kinematic::AttitudeIntegrator attitude_;
  std::mt19937_64 rng_;
  kinematic::Mismatch mismatch_;
  kinematic::Commands commands_;

  double time_ = 0.0;
  JointVector joints_ = JointVector::Zero();
  Eigen::Isometry3d world_from_flange_ = Eigen::Isometry3d::Identity();
  Eigen::Quaterniond rotation_ = Eigen::Quaterniond::Identity();  // hand <- object
  Grip grip_;
  double press_ = 0.0;
  bool gripped_ = true;
  bool placed_once_ = false;
  Eigen::Isometry3d released_pose_ = Eigen::Isometry3d::Identity();  // world <- object
  robot::SensorFrame latest_;
};

Simulation::Simulation(const WorldConfig& config, const KinematicOptions& options,
                       geometry::TriangleMesh mesh, const Eigen::Quaterniond& object_in_hand)
    : config_(kinematic::validated(config)),
      options_(kinematic::validated(options, config)),
      mesh_(geometry::centredSolid(std::move(mesh), "KinematicWorld object mesh")),
      renderer_(config_.gripper, mesh_),
      support_(mesh_),
      attitude_(options_.integrator_tolerance, 1e-3 * options_.integrator_tolerance),
      rng_(config_.seed),
      mismatch_(config_),
      commands_(config_, options_) {
  place(object_in_hand);
}

// The cylinder support of each roller (gel indented by the preload) fixes the fingers; the
// object is then shifted along the grasp axis so both fingers sit symmetrically.
Grip Simulation::grip(const Eigen::Quaterniond& rotation, Eigen::Vector3d position,
                      const JointVector& joints) const {
  const robot::GripperModel& model = config_.gripper;
  const double radius = model.roller_radius - options_.gel_indentation;
  std::array<double, 2> axis_x{};
  Grip result;
  for (Side side : robot::kBothSides) {
    const Eigen::Matrix3d hand_from_roller = model.rollerFrame(side, joints).linear();
    Eigen::Isometry3d frame_from_object = Eigen::Isometry3d::Identity();
    frame_from_object.linear() = hand_from_roller.transpose() * rotation.toRotationMatrix();
    frame_from_object.translation() = hand_from_roller.transpose() * position;
    kinematic::CylinderSupport support;
    // The last contact on this side is a surface point near the new one: its value bounds the
    // search, which finds the same support sooner.
    std::optional<Eigen::Vector3d>& hint = last_contact_[robot::index(side)];
    if (!support_.find(frame_from_object, radius, 0.5 * model.roller_length, support,
                       hint ? &*hint : nullptr)) {
      throw std::invalid_argument("KinematicWorld: the object does not reach the " +
                                  std::string(side == Side::kLeft ? "left" : "right") +
                                  " roller within its length");
    }
    hint = frame_from_object.inverse() * support.contact;
    axis_x[robot::index(side)] = (hand_from_roller * Eigen::Vector3d(support.offset, 0, 0)).x();
    result.contacts[robot::index(side)] = hand_from_roller * support.contact;
    result.across_share[robot::index(side)] = (support.contact.x() - support.offset) / radius;
  }
  const double shift = -0.5 * (axis_x[0] + axis_x[1]);
  position.x() += shift;
  for (Eigen::Vector3d& contact : result.contacts)
    contact.x() += shift;
  result.position = position;
  result.finger = 0.5 * (axis_x[1] - axis_x[0]) - model.finger_offset;
  return result;
}

void Simulation::place(const Eigen::Quaterniond& object_in_hand) {
  if (!object_in_hand.coeffs().allFinite() || object_in_hand.norm() < 1e-9) {
    throw std::invalid_argument("KinematicWorld: object_in_hand is not a finite rotation");
  }
  const Eigen::Quaterniond rotation = object_in_hand.normalized();
  const Grip placed = grip(
      rotation, Eigen::Vector3d(0.0, mismatch_.axialOffset(), -options_.hang_below_axes), joints_);
  const robot::JointLimits& limits = config_.gripper.limits;
  if (placed.finger > limits.finger_max) {
    throw std::invalid_argument(
        "KinematicWorld: the object is too wide for the gripper: closing "
        "on it needs finger position " +
        std::to_string(placed.finger) +
        " m, beyond finger_max = " + std::to_string(limits.finger_max));
  }
  if (placed.finger < limits.finger_min) {
    throw std::invalid_argument(
        "KinematicWorld: the object is too thin to grasp: closing on it "
        "needs finger position " +
        std::to_string(placed.finger) +
        " m, below finger_min = " + std::to_string(limits.finger_min));
  }
  if (!(placed.halfSeparation() > 0.0)) {
    throw std::invalid_argument("KinematicWorld: the contacts do not straddle the grasp centre");
  }
  rotation_ = rotation;
  grip_ = placed;
  press_ = 0.0;
  gripped_ = true;
  joints_[robot::kLeftFinger] = joints_[robot::kRightFinger] = placed.finger;
  const double setpoint = std::max(limits.finger_min, placed.finger - options_.initial_squeeze);
  commands_.setFingers(setpoint);
  // First placement: the hand points down (hand z = world up) above the surface centre. A
  // re-grasp keeps the arm where it is unless the new orientation would reach into the table.
  if (!placed_once_) {
    world_from_flange_ = Eigen::Isometry3d::Identity();
    world_from_flange_.translation() = config_.cell.support->top_centre;
  }
  Eigen::Vector2d where;
  const double lowest = lowestPoint(worldFromObject(), where);
  const double table = config_.cell.support->height();
  if (!placed_once_ || lowest < table) {
    world_from_flange_.translation().z() += table + options_.initial_clearance - lowest;
  }
  placed_once_ = true;
  record();
}

Eigen::Isometry3d Simulation::handFromObject() const {
  if (!gripped_) return worldFromHand().inverse() * released_pose_;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotation_.toRotationMatrix();
  pose.translation() = grip_.position;
  return pose;
}

Eigen::Isometry3d Simulation::worldFromObject() const {
  return gripped_ ? worldFromHand() * handFromObject() : released_pose_;
}

// Lowest world z of the object (a linear function is smallest at a vertex) and its xy.
double Simulation::lowestPoint(const Eigen::Isometry3d& world_from_object,
                               Eigen::Vector2d& where) const {
  const Eigen::Vector3d up = world_from_object.linear().row(2).transpose();
  int lowest = 0;
  double lowest_z = up.dot(mesh_.vertices.col(0));
  for (int i = 1; i < mesh_.vertexCount(); ++i) {
    const double z = up.dot(mesh_.vertices.col(i));
    if (z < lowest_z) {
      lowest_z = z;
      lowest = i;
    }
  }
  where = (world_from_object * mesh_.vertices.col(lowest)).head<2>();
  return lowest_z + world_from_object.translation().z();
}

// How far the support surface pushes the object up in the hand; stops the arm when the push
// would exceed the in-hand travel.
double Simulation::surfacePush(const Eigen::Quaterniond& rotation,
                               const Eigen::Vector3d& free_position) {
  Eigen::Isometry3d hand_from_object = Eigen::Isometry3d::Identity();
  hand_from_object.linear() = rotation.toRotationMatrix();
  hand_from_object.translation() = free_position;
  Eigen::Vector2d where;
  const double lowest = lowestPoint(worldFromHand() * hand_from_object, where);
  const robot::SupportSurface& table = *config_.cell.support;
  const Eigen::Vector2d offset = where - table.top_centre.head<2>();
  const bool over_table = (offset.array().abs() <= 0.5 * table.size.array()).all();
  const double needed = over_table ? table.height() - lowest : 0.0;
  if (needed > options_.max_press_travel) {
    world_from_flange_.translation().z() += needed - options_.max_press_travel;
  }
  return std::clamp(needed, 0.0, options_.max_press_travel);
}

void Simulation::advanceJoints(double h, robot::JointRates& effective) {
  const robot::JointLimits& limits = config_.gripper.limits;
  const robot::JointRates& rates = commands_.rates();
  effective = rates;
  for (Side side : robot::kBothSides) {
    const int i = robot::index(side);
    const int joint = robot::pitchJoint(side);
    const double target =
        std::clamp(joints_[joint] + rates.pitch[i] * h, limits.pitch_min, limits.pitch_max);
    effective.pitch[i] = (target - joints_[joint]) / h;
    joints_[joint] = target;
    joints_[robot::rollJoint(side)] += rates.roll[i] * h;
  }
  joints_[robot::kWrist] += rates.wrist * h;
}

void Simulation::advanceFlange(double h) {
  const Eigen::Vector3d& angular = commands_.flangeAngular();
  const double angle = angular.norm() * h;
  if (angle > 0.0) {
    world_from_flange_.linear() =
        Eigen::AngleAxisd(angle, angular.normalized()).toRotationMatrix() *
        world_from_flange_.linear();
  }
  world_from_flange_.translation() += commands_.flangeLinear() * h;
}

void Simulation::updateGrip(const Eigen::Quaterniond& rotation) {
  const Eigen::Vector3d free_position(grip_.position.x(), mismatch_.axialOffset(),
                                      -options_.hang_below_axes);
  press_ = surfacePush(rotation, free_position);
  const Eigen::Vector3d up_in_hand = worldFromHand().linear().transpose().col(2);
  const Grip next = grip(rotation, free_position + press_ * up_in_hand, joints_);
  rotation_ = rotation;
  grip_ = next;
  joints_[robot::kLeftFinger] = joints_[robot::kRightFinger] = next.finger;
}

void Simulation::substep(double h) {
  // A finger opened beyond its contact lets go of the object where it is.
  if (gripped_ && (commands_.finger(Side::kLeft) > grip_.finger ||
                   commands_.finger(Side::kRight) > grip_.finger)) {
    released_pose_ = worldFromObject();
    gripped_ = false;
    press_ = 0.0;
  }
  RollingField field;
  field.model = &config_.gripper;
  field.joints = joints_;
  robot::JointRates effective;
  advanceJoints(h, effective);
  advanceFlange(h);
  if (!gripped_) {
    joints_[robot::kLeftFinger] = commands_.finger(Side::kLeft);
    joints_[robot::kRightFinger] = commands_.finger(Side::kRight);
    return;
  }
  // No slip at both contacts, the fingers free along the grasp axis: the object's rotation is
  // fixed by the roller surface speeds perpendicular to that axis (r w cos(phi) at each
  // contact) over the contacts' separation along it. The mismatch (off: its factors are exactly
  // 1) scales each contact's part by the slip at that contact and the whole rolling part by the
  // rolling-ratio error.
  const std::array<double, 2> contact_shares = mismatch_.contactShares(field.joints);
  for (Side side : robot::kBothSides) {
    const int i = robot::index(side);
    field.rolling.roll[i] = grip_.across_share[i] * effective.roll[i] * contact_shares[i];
  }
  field.pitching.pitch = effective.pitch;
  field.half_separation = grip_.halfSeparation();
  field.pitch_drags = press_ <= 0.0;
  const SlipModel& slip = config_.slip;
  field.transmitted = 1.0 - slip.fraction;
  if (slip.noise_sigma > 0.0) {
    field.transmitted += std::normal_distribution<double>(0.0, slip.noise_sigma)(rng_);
  }
  field.transmitted *= mismatch_.rollingRatio();
  const Eigen::Quaterniond rotation = attitude_.advance(rotation_, h, field);
  if (mismatch_.wobbles()) mismatch_.addTurn(rotation.angularDistance(rotation_));
  updateGrip(rotation);
}

void Simulation::record() {
  latest_.time = time_;
  latest_.flange_pose = world_from_flange_;
  latest_.joints = joints_;
  if (config_.encoder_noise_sigma > 0.0) {
    std::normal_distribution<double> encoder(0.0, config_.encoder_noise_sigma);
    for (int j = 0; j < robot::kJointCount; ++j)
      latest_.joints[j] += encoder(rng_);
  }
  mismatch_.perturbJoints(latest_.joints);
  const Eigen::Isometry3d hand_from_object = handFromObject();
  for (Side side : robot::kBothSides) {
    const Eigen::Isometry3d roller_from_object =
        config_.gripper.rollerFrame(side, joints_).inverse() * hand_from_object;
    robot::TactileMap& map = latest_.tactile[robot::index(side)];
    // Rendered even when the mismatch then drops it, so the depth noise draws stay the same.
    renderer_.render(roller_from_object, config_.depth_noise_sigma, rng_, map);
    mismatch_.perturbMap(map);
  }
}

const robot::SensorFrame& Simulation::step(double dt) {
  kinematic::requireStep(dt);
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt / config_.frame_period - 1e-9)));
  const double h = dt / substeps;
  for (int i = 0; i < substeps; ++i) {
    substep(h);
    time_ += h;
  }
  record();
  return latest_;
}

// The robot's view: commands in, readings out, nothing else.
class GrasperView final : public robot::RollerGrasper {
 public:
  explicit GrasperView(Simulation& simulation) : simulation_(simulation) {}
  [[nodiscard]] const robot::GripperModel& model() const override {
    return simulation_.config().gripper;
  }
  void commandJointRates(const robot::JointRates& rates) override {
    simulation_.commands().setJointRates(rates);
  }
  void commandFingerSetpoint(Side side, double position) override {
    simulation_.commands().setFinger(side, position);
  }
  void commandFlangeTwist(const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) override {
    simulation_.commands().setFlangeTwist(linear, angular);
  }
  robot::SensorFrame step(double dt) override { return simulation_.step(dt); }
  [[nodiscard]] const robot::SensorFrame& latest() const override { return simulation_.latest(); }

 private:
  Simulation& simulation_;
};

// The evaluation's view: ground truth, read only.
class OracleView final : public Oracle {
 public:
  explicit OracleView(const Simulation& simulation) : simulation_(simulation) {}
  [[nodiscard]] const geometry::TriangleMesh& objectMesh() const override {
    return simulation_.mesh();
  }
  [[nodiscard]] Eigen::Isometry3d objectPose() const override {
    return simulation_.worldFromObject();
  }
  [[nodiscard]] Eigen::Isometry3d objectInHand() const override {
    return simulation_.handFromObject();
  }

 private:
  const Simulation& simulation_;
};

}  // namespace

struct KinematicWorld::Impl {
  Simulation simulation;
  GrasperView grasper{simulation};
  OracleView oracle{simulation};
  Impl(const WorldConfig& config, const KinematicOptions& options, geometry::TriangleMesh mesh,
       const Eigen::Quaterniond& object_in_hand)
      : simulation(config, options, std::move(mesh), object_in_hand) {}
};

KinematicWorld::KinematicWorld(const WorldConfig& config, geometry::TriangleMesh object_mesh,
                               const Eigen::Quaterniond& object_in_hand)
    : KinematicWorld(config, KinematicOptions{}, std::move(object_mesh), object_in_hand) {}

KinematicWorld::KinematicWorld(const WorldConfig& config, const KinematicOptions& options,
                               geometry::TriangleMesh object_mesh,
                               const Eigen::Quaterniond& object_in_hand)
    : impl_(std::make_unique<Impl>(config, options, std::move(object_mesh), object_in_hand)) {}

KinematicWorld::~KinematicWorld() = default;

robot::RollerGrasper& KinematicWorld::grasper() {
  return impl_->grasper;
}
const Oracle& KinematicWorld::oracle() const {
  return impl_->oracle;
}

void KinematicWorld::setObjectInHand(const Eigen::Quaterniond& object_in_hand) {
  impl_->simulation.place(object_in_hand);
}

}  // namespace tactex::sim
