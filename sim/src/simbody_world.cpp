// SimbodyWorld: the robot interface and the oracle over the Simbody model. Why each setting
// has its default, with the measurements behind it: README, "Simbody model choices".
//
// The model:
//  - Rollers: each roller's gel is a finite cylinder of the roller's radius and length
//    (simbody_roller_contact.hpp: Simbody has a cylinder geometry but no tracker for it
//    against a mesh, so ours hands the mesh faces inside the cylinder to Simbody's
//    elastic-foundation contact). The model samples face centroids, so objects need faces
//    small next to a contact patch. roller_shape "spheres" keeps the older stand-in, a row of
//    `spheres_per_roller` spheres on the axis, whose bumps, tilted normals and caps past the
//    roller ends the cylinder does not have.
//  - Contact: gel and fixture stiffness per unit strain over an elastic-foundation layer of
//    the object's surface, Hunt-Crossley dissipation, and regularized friction (no true
//    stiction: a held object creeps at a rate proportional to the transition velocity).
//  - Fingers: a spring toward the commanded setpoint with damping; the initial setpoint lies
//    `grip_squeeze` inside first contact.
//  - Integrator: CPodes (BDF, Newton iteration) at `accuracy`, order at most `max_bdf_order`.
//    Steps end exactly on each frame (no interpolation) so commands act on the state they were
//    issued in; an unchanged command costs no integrator restart.
//  - The flange, wrist, pitch and roll joints have prescribed velocities (an ideal stiff
//    servo); the fingers are the only compliant gripper joints. Rollers and fixtures share a
//    contact clique: the model assumes the arm keeps the rollers off the table and plate and
//    only the object touches them. The table is a half-space at the support surface's height
//    (it extends under the hole plate); the plate is the work cell's plate as a closed mesh
//    with the hole cut out (robot::holePlateMesh at kPlatePolarSamples polar angles).
//  - Slip: Simbody's friction gives the physical slip. WorldConfig::slip adds emulated slip:
//    the roll encoder integrates the commanded rate, while the gel shell turns at
//    (1 - fraction) (1 + noise_sigma * N(0, 1)) of it, redrawn every step.
#include "tactex/sim/simbody_world.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

#include "simbody_model.hpp"
#include "tactex/robot/hole_plate_mesh.hpp"
#include "tactex/sim/tactile_renderer.hpp"

namespace tactex::sim {

const robot::ParameterList<SimbodyWorldOptions>& SimbodyWorldOptions::parameters() {
  using robot::ValueRange;
  using O = SimbodyWorldOptions;
  static const robot::ParameterList<O> list = [] {
    robot::ParameterList<O> built("SimbodyWorldOptions");
    built
        .real("initial_hand_height", &O::initial_hand_height, "m", ValueRange::positive(),
              "height of the grasp centre above the support surface at the start")
        .real("object_density", &O::object_density, "kg/m^3", ValueRange::positive(),
              "density of the object, uniform")
        .choice("roller_shape", &O::roller_shape, {"cylinder", "spheres"},
                "contact geometry of each roller's gel: its cylinder, or a row of spheres")
        .integer("spheres_per_roller", &O::spheres_per_roller, "", ValueRange::atLeast(1),
                 "contact spheres standing in for each roller when roller_shape is spheres")
        .real("gel_stiffness", &O::gel_stiffness, "Pa", ValueRange::positive(),
              "roller gel stiffness per unit strain of the elastic layer")
        .real("gel_layer_thickness", &O::gel_layer_thickness, "m", ValueRange::positive(),
              "thickness of the elastic-foundation layer of the object surface")
        .real("fixture_stiffness", &O::fixture_stiffness, "Pa", ValueRange::positive(),
              "table and plate stiffness per unit strain")
        .real("dissipation", &O::dissipation, "s/m", ValueRange::nonNegative(),
              "Hunt-Crossley dissipation of every contact")
        .real("roller_friction", &O::roller_friction, "", ValueRange::positive(),
              "friction coefficient of the gel on the object, static = dynamic")
        .real("fixture_friction", &O::fixture_friction, "", ValueRange::positive(),
              "friction coefficient of the table and plate on the object, below twice "
              "roller_friction")
        .real("transition_velocity", &O::transition_velocity, "m/s", ValueRange::positive(),
              "Stribeck transition velocity of the friction model")
        .real("finger_stiffness", &O::finger_stiffness, "N/m", ValueRange::positive(),
              "spring pulling each finger toward its setpoint")
        .real("finger_damping", &O::finger_damping, "N s/m", ValueRange::nonNegative(),
              "damping of each finger")
        .real("grip_squeeze", &O::grip_squeeze, "m", ValueRange::nonNegative(),
              "how far inside first contact the initial finger setpoint lies")
        .real("accuracy", &O::accuracy, "", ValueRange::positive(),
              "relative accuracy of the CPodes integrator")
        .integer("max_bdf_order", &O::max_bdf_order, "", ValueRange::closed(1, 5),
                 "highest BDF order CPodes may use")
        .real("settle_time", &O::settle_time, "s", ValueRange::nonNegative(),
              "time simulated in the constructor so that the grasp is at rest");
    return built;
  }();
  return list;
}

void SimbodyWorldOptions::validate() const {
  parameters().validate(*this);
  if (!object_offset_in_hand.allFinite()) {
    throw robot::InvalidParameter("SimbodyWorldOptions.object_offset_in_hand is not finite");
  }
  if (fixture_friction >= 2.0 * roller_friction) {
    throw robot::InvalidParameter(
        "SimbodyWorldOptions.fixture_friction = " + robot::formatParameterValue(fixture_friction) +
        ", expected below twice roller_friction = " +
        robot::formatParameterValue(2.0 * roller_friction));
  }
}

namespace {

// Polar angles of the plate mesh's hole wall and rim (see robot::PlateMeshOptions).
constexpr int kPlatePolarSamples = 120;

using robot::index;
using robot::kBothSides;
using robot::Side;

const char* sideName(Side side) {
  return side == Side::kLeft ? "left" : "right";
}

void requireFiniteWithin(double value, double limit, const std::string& what) {
  if (!std::isfinite(value) || std::abs(value) > limit) {
    throw std::invalid_argument(
        what + " = " + std::to_string(value) +
        ", expected a finite value with magnitude <= " + std::to_string(limit));
  }
}

// The finger position at which one roller first touches the object (vertices in the hand
// frame): the largest axis distance at which some vertex is still inside the roller's contact
// geometry (its cylinder, or its row of spheres).
std::optional<double> firstContactFinger(const robot::GripperModel& g,
                                         const SimbodyWorldOptions& opt,
                                         const Eigen::Matrix3Xd& vertices, Side side) {
  const double r = g.roller_radius;
  const double s = robot::sign(side);
  std::optional<double> axis_distance;
  const auto consider = [&](double rest, int v) {
    if (rest <= 0.0) return;
    const double needed = s * vertices(0, v) + std::sqrt(rest);
    if (!axis_distance || needed > *axis_distance) axis_distance = needed;
  };
  for (int v = 0; v < vertices.cols(); ++v) {
    const double z2 = vertices(2, v) * vertices(2, v);
    if (opt.roller_shape == "cylinder") {
      if (std::abs(vertices(1, v)) <= 0.5 * g.roller_length) consider(r * r - z2, v);
      continue;
    }
    const int spheres = opt.spheres_per_roller;
    for (int k = 0; k < spheres; ++k) {
      const double dy = vertices(1, v) - g.roller_length * ((k + 0.5) / spheres - 0.5);
      consider(r * r - dy * dy - z2, v);
    }
  }
  if (!axis_distance) return std::nullopt;
  return *axis_distance - g.finger_offset;
}

}  // namespace

struct SimbodyWorld::Impl {
  class Grasper final : public robot::RollerGrasper {
   public:
    explicit Grasper(Impl& world) : world_(world) {}
    [[nodiscard]] const robot::GripperModel& model() const override {
      return world_.config.gripper;
    }
    void commandJointRates(const robot::JointRates& rates) override;
    void commandFingerSetpoint(Side side, double position) override;
    void commandFlangeTwist(const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) override;
    robot::SensorFrame step(double dt) override { return world_.step(dt); }
    [[nodiscard]] const robot::SensorFrame& latest() const override { return world_.latest; }

   private:
    Impl& world_;
  };

  class Truth final : public Oracle {
   public:
    explicit Truth(const Impl& world) : world_(world) {}
    [[nodiscard]] const geometry::TriangleMesh& objectMesh() const override { return world_.mesh; }
    [[nodiscard]] Eigen::Isometry3d objectPose() const override {
      return world_.model->worldFromObject();
    }
    [[nodiscard]] Eigen::Isometry3d objectInHand() const override {
      const Eigen::Isometry3d hand =
          robot::GripperModel::handFrame(world_.model->worldFromFlange(), world_.model->joints());
      return hand.inverse() * world_.model->worldFromObject();
    }

   private:
    const Impl& world_;
  };

  Impl(const WorldConfig& cfg, geometry::TriangleMesh object_mesh, const Eigen::Quaterniond& q,
       const SimbodyWorldOptions& opt);

  robot::SensorFrame& step(double dt);
  void applyRates(double dt);
  void makeReading();

  WorldConfig config;
  SimbodyWorldOptions options;
  geometry::TriangleMesh mesh;  // centred on its volume centroid
  std::unique_ptr<SimbodyModel> model;
  TactileRenderer renderer;
  std::mt19937_64 rng;
  std::normal_distribution<double> unit_normal{0.0, 1.0};
  robot::JointRates rates;
  std::array<double, 2> roll_encoder{0.0, 0.0};  // integral of the commanded roll rate
  double time_origin = 0.0;
  robot::SensorFrame latest;
  Grasper grasper{*this};
  Truth truth{*this};
};

namespace {

SimbodyModelSpec placeGrasp(const WorldConfig& cfg, const SimbodyWorldOptions& opt,
                            const geometry::TriangleMesh& mesh, const Eigen::Quaterniond& q) {
  const robot::GripperModel& g = cfg.gripper;
  const robot::SupportSurface& table = cfg.cell.requireSupport("SimbodyWorld");
  const robot::HolePlate& plate = cfg.cell.requirePlate("SimbodyWorld");
  if (!q.coeffs().allFinite() || q.norm() < 1e-9) {
    throw std::invalid_argument("SimbodyWorld: object_in_hand quaternion is not finite/unit");
  }
  SimbodyModelSpec spec;
  spec.config = cfg;
  spec.options = opt;
  spec.object_mesh = mesh;
  spec.hand_from_object = Eigen::Translation3d(opt.object_offset_in_hand) * q.normalized();
  const Eigen::Matrix3Xd in_hand = spec.hand_from_object * mesh.vertices;
  for (Side side : kBothSides) {
    const std::optional<double> contact = firstContactFinger(g, opt, in_hand, side);
    if (!contact || *contact < g.limits.finger_min) {
      throw std::invalid_argument(std::string("SimbodyWorld: the object does not reach the ") +
                                  sideName(side) + " roller even with the finger closed to " +
                                  std::to_string(g.limits.finger_min) + " m");
    }
    if (*contact > g.limits.finger_max) {
      throw std::invalid_argument(std::string("SimbodyWorld: the object needs the ") +
                                  sideName(side) + " finger at " + std::to_string(*contact) +
                                  " m, wider than the gripper opens (" +
                                  std::to_string(g.limits.finger_max) + " m)");
    }
    spec.finger_position[index(side)] = *contact;
    spec.finger_setpoint[index(side)] = std::max(g.limits.finger_min, *contact - opt.grip_squeeze);
  }
  spec.world_from_flange = Eigen::Isometry3d::Identity();
  spec.world_from_flange.translation() =
      table.top_centre + Eigen::Vector3d(0.0, 0.0, opt.initial_hand_height);
  const double lowest =
      (spec.world_from_flange * in_hand.colwise().homogeneous()).row(2).minCoeff();
  if (lowest <= table.height()) {
    throw std::invalid_argument("SimbodyWorld: initial_hand_height " +
                                std::to_string(opt.initial_hand_height) +
                                " m puts the object into the table");
  }
  spec.plate_mesh = robot::holePlateMesh(plate, {kPlatePolarSamples}).transformed(plate.pose);
  return spec;
}

}  // namespace

SimbodyWorld::Impl::Impl(const WorldConfig& cfg, geometry::TriangleMesh object_mesh,
                         const Eigen::Quaterniond& q, const SimbodyWorldOptions& opt)
    : config(cfg),
      options(opt),
      mesh(geometry::centredSolid(std::move(object_mesh), "SimbodyWorld object mesh")),
      model(std::make_unique<SimbodyModel>(placeGrasp(cfg, opt, mesh, q))),
      renderer(cfg.gripper, mesh),
      rng(cfg.seed) {
  model->advanceTo(opt.settle_time);
  time_origin = model->time();
  makeReading();
}

void SimbodyWorld::Impl::Grasper::commandJointRates(const robot::JointRates& r) {
  const robot::JointLimits& lim = world_.config.gripper.limits;
  requireFiniteWithin(r.wrist, lim.wrist_rate_max, "commandJointRates: wrist rate (rad/s)");
  for (Side side : kBothSides) {
    const std::string name = sideName(side);
    requireFiniteWithin(r.pitch[index(side)], lim.pitch_rate_max,
                        "commandJointRates: " + name + " pitch rate (rad/s)");
    requireFiniteWithin(r.roll[index(side)], lim.roll_rate_max,
                        "commandJointRates: " + name + " roll rate (rad/s)");
  }
  world_.rates = r;
}

void SimbodyWorld::Impl::Grasper::commandFingerSetpoint(Side side, double position) {
  const robot::JointLimits& lim = world_.config.gripper.limits;
  if (!std::isfinite(position) || position < lim.finger_min || position > lim.finger_max) {
    throw std::invalid_argument(std::string("commandFingerSetpoint: ") + sideName(side) +
                                " finger = " + std::to_string(position) + " m, expected within [" +
                                std::to_string(lim.finger_min) + ", " +
                                std::to_string(lim.finger_max) + "]");
  }
  world_.model->setFingerSetpoint(side, position);
}

void SimbodyWorld::Impl::Grasper::commandFlangeTwist(const Eigen::Vector3d& linear,
                                                     const Eigen::Vector3d& angular) {
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(linear[k]) || !std::isfinite(angular[k])) {
      throw std::invalid_argument("commandFlangeTwist: component " + std::to_string(k) +
                                  " is not finite (linear " + std::to_string(linear[k]) +
                                  " m/s, angular " + std::to_string(angular[k]) + " rad/s)");
    }
  }
  world_.model->setFlangeTwist(linear, angular);
}

void SimbodyWorld::Impl::applyRates(double dt) {
  const robot::JointVector q = model->joints();
  const robot::JointLimits& lim = config.gripper.limits;
  model->setWristRate(rates.wrist);
  for (Side side : kBothSides) {
    const int i = index(side);
    // A pitch joint stops at its limit: the rate is cut so the step ends exactly there. Inside
    // the limits the commanded rate goes through untouched (an unchanged rate is free).
    const double pitch = q[robot::pitchJoint(side)];
    const double free_target = pitch + rates.pitch[i] * dt;
    const double target = std::clamp(free_target, lim.pitch_min, lim.pitch_max);
    model->setPitchRate(side, target == free_target ? rates.pitch[i] : (target - pitch) / dt);
    double share = 1.0 - config.slip.fraction;
    if (config.slip.noise_sigma > 0.0) share *= 1.0 + config.slip.noise_sigma * unit_normal(rng);
    model->setRollRate(side, rates.roll[i] * share);
    roll_encoder[i] += rates.roll[i] * dt;
  }
}

robot::SensorFrame& SimbodyWorld::Impl::step(double dt) {
  if (!std::isfinite(dt) || !(dt > 0.0)) {
    throw std::invalid_argument("step: dt = " + std::to_string(dt) + " s, expected > 0");
  }
  applyRates(dt);
  model->advanceTo(model->time() + dt);
  makeReading();
  return latest;
}

void SimbodyWorld::Impl::makeReading() {
  latest.time = model->time() - time_origin;
  const robot::JointVector truth_q = model->joints();
  latest.joints = truth_q;
  for (Side side : kBothSides)
    latest.joints[robot::rollJoint(side)] = roll_encoder[index(side)];
  for (int j = 0; j < robot::kJointCount; ++j) {
    latest.joints[j] += config.encoder_noise_sigma * unit_normal(rng);
  }
  latest.flange_pose = model->worldFromFlange();
  const Eigen::Isometry3d world_from_object = model->worldFromObject();
  for (Side side : kBothSides) {
    const Eigen::Isometry3d roller_from_object =
        model->worldFromRoller(side).inverse() * world_from_object;
    renderer.render(roller_from_object, config.depth_noise_sigma, rng, latest.tactile[index(side)]);
  }
}

SimbodyWorld::SimbodyWorld(const WorldConfig& config, geometry::TriangleMesh object_mesh,
                           const Eigen::Quaterniond& object_in_hand)
    : SimbodyWorld(config, std::move(object_mesh), object_in_hand, SimbodyWorldOptions{}) {}

SimbodyWorld::SimbodyWorld(const WorldConfig& config, geometry::TriangleMesh object_mesh,
                           const Eigen::Quaterniond& object_in_hand,
                           const SimbodyWorldOptions& options) {
  config.validate();
  options.validate();
  // This world turns the gel shells at (1 - fraction) of the commanded roll rate, and they
  // must turn: fraction stays below 1 here.
  if (!(config.slip.fraction < 1.0)) {
    throw robot::InvalidParameter(
        "WorldConfig.slip.fraction = " + robot::formatParameterValue(config.slip.fraction) +
        ", expected below 1 in the Simbody world");
  }
  // The kinematic world's mismatch fields would be silently ignored here: refuse them.
  config.requireNoKinematicMismatch("the Simbody world");
  impl_ = std::make_unique<Impl>(config, std::move(object_mesh), object_in_hand, options);
}

SimbodyWorld::~SimbodyWorld() = default;

robot::RollerGrasper& SimbodyWorld::grasper() {
  return impl_->grasper;
}

const Oracle& SimbodyWorld::oracle() const {
  return impl_->truth;
}

std::vector<RollerContact> SimbodyWorld::rollerContacts() const {
  // The model reports in the world frame; contacts are read in the hand frame.
  const Eigen::Isometry3d hand =
      robot::GripperModel::handFrame(impl_->model->worldFromFlange(), impl_->model->joints());
  const Eigen::Isometry3d hand_from_world = hand.inverse();
  std::vector<RollerContact> contacts = impl_->model->rollerContacts();
  for (RollerContact& c : contacts) {
    c.point = hand_from_world * c.point;
    c.normal = hand_from_world.linear() * c.normal;
    c.tangential = hand_from_world.linear() * c.tangential;
    c.slip = hand_from_world.linear() * c.slip;
  }
  return contacts;
}

double SimbodyWorld::simulatedTime() const {
  return impl_->latest.time;
}

}  // namespace tactex::sim
