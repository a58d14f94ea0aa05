// Building and integrating the Simbody multibody of the roller grasper world.
//
// Tree: Ground -> flange (Free, velocity prescribed to the commanded twist) -> wrist (Pin about
// the hand z) -> per side: finger (Slider along +-hand x, free: spring + damper + stops) ->
// pitch (Pin about hand x, velocity prescribed) -> roller shell (Pin about the roller axis,
// velocity prescribed; carries the contact spheres). The object is a Free body off Ground.
// Mobilizer frames are chosen so that every body frame is aligned with the hand frame at zero
// joint angles; then each coordinate is exactly the joint of joints.hpp (right-handed angles,
// finger positive opening) and the roller sensor frame is a fixed rotation of the pitch body.
#include "simbody_model.hpp"

#include <Simbody.h>

#include <cmath>

#include "simbody_mass_properties.hpp"
#include "simbody_roller_contact.hpp"

namespace tactex::sim {
namespace {

using robot::index;
using robot::kBothSides;
using robot::Side;

// Gripper links are driven (prescribed) except the finger slide, whose moving mass decides
// how fast the compliant finger follows the object: 50 g, a light finger with its roller.
constexpr double kLinkMass = 0.05;      // kg
constexpr double kLinkGyration = 0.02;  // m
constexpr double kStopStiffness = 1e5;  // N/m of the finger's end stops
constexpr double kStopDissipation = 1.0;

SimTK::Vec3 toVec3(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}
Eigen::Vector3d toEigen(const SimTK::Vec3& v) {
  return {v[0], v[1], v[2]};
}

SimTK::Transform toTransform(const Eigen::Isometry3d& pose) {
  SimTK::Mat33 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r(i, j) = pose.linear()(i, j);
  return SimTK::Transform(SimTK::Rotation(r, true), toVec3(pose.translation()));
}

Eigen::Isometry3d toIsometry(const SimTK::Transform& x) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      pose.linear()(i, j) = x.R().asMat33()(i, j);
  pose.translation() = toEigen(x.p());
  return pose;
}

SimTK::Body::Rigid linkBody() {
  return SimTK::Body::Rigid(SimTK::MassProperties(
      kLinkMass, SimTK::Vec3(0), SimTK::UnitInertia(kLinkGyration * kLinkGyration)));
}

SimTK::PolygonalMesh toPolygonalMesh(const geometry::TriangleMesh& mesh) {
  SimTK::PolygonalMesh poly;
  for (int v = 0; v < mesh.vertexCount(); ++v)
    poly.addVertex(toVec3(mesh.vertices.col(v)));
  SimTK::Array_<int> face(3);
  for (int f = 0; f < mesh.faceCount(); ++f) {
    for (int k = 0; k < 3; ++k)
      face[k] = mesh.faces(k, f);
    poly.addFace(face);
  }
  return poly;
}

// A frame whose z axis (the axis a Pin turns about) points along `axis`.
SimTK::Transform pinFrame(const SimTK::Vec3& axis, const SimTK::Vec3& origin = SimTK::Vec3(0)) {
  return SimTK::Transform(SimTK::Rotation(SimTK::UnitVec3(axis), SimTK::ZAxis), origin);
}

// Simbody combines two surfaces' friction as 2 a b / (a + b). Given the object's own
// coefficient, the coefficient a partner needs so that the pair gets `wanted`.
double partnerFriction(double object_mu, double wanted) {
  return wanted * object_mu / (2.0 * object_mu - wanted);
}

}  // namespace

struct SimbodyModel::Impl {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::ContactTrackerSubsystem tracker{system};
  SimTK::CompliantContactSubsystem contact{system, tracker};

  SimTK::MobilizedBody::Free flange;
  SimTK::MobilizedBody::Pin wrist;
  std::array<SimTK::MobilizedBody::Slider, 2> finger;
  std::array<SimTK::MobilizedBody::Pin, 2> pitch;
  std::array<SimTK::MobilizedBody::Pin, 2> roller;
  SimTK::MobilizedBody::Free object;

  SimTK::Motion::Steady flange_motion;
  SimTK::Motion::Steady wrist_motion;
  std::array<SimTK::Motion::Steady, 2> pitch_motion;
  std::array<SimTK::Motion::Steady, 2> roll_motion;
  std::array<SimTK::Force::MobilityLinearSpring, 2> finger_spring;
  std::array<SimTK::Rotation, 2> pitch_from_sensor;

  // Which roller surface each contact surface is, by ContactSurfaceIndex (side, and the sphere
  // or 0 for a cylinder; -1 for the object and the fixtures), filled once the topology is
  // realized.
  std::vector<std::pair<int, int>> roller_surface;
  std::vector<double> sphere_y;  // roller frame y of each sphere's centre (sphere rollers)
  bool cylinder_rollers = true;

  std::unique_ptr<SimTK::CPodesIntegrator> integrator;
  bool commands_changed = false;

  void build(const SimbodyModelSpec& spec);
  void buildGripper(const SimbodyModelSpec& spec, SimTK::ContactCliqueId tool_clique);
  void buildObject(const SimbodyModelSpec& spec, double object_mu);
  void buildFixtures(const SimbodyModelSpec& spec, SimTK::ContactCliqueId tool_clique,
                     double object_mu);
  void initialState(const SimbodyModelSpec& spec);

  SimTK::State& state() { return integrator->updAdvancedState(); }
  // A command edits the state's discrete variables, which drops its realization; reading
  // poses needs the Velocity stage back (Simbody's cache is mutable, the state is not).
  const SimTK::State& readState() const {
    const SimTK::State& s = integrator->getAdvancedState();
    if (s.getSystemStage() < SimTK::Stage::Velocity) system.realize(s, SimTK::Stage::Velocity);
    return s;
  }
  void markChanged() { commands_changed = true; }
};

void SimbodyModel::Impl::buildGripper(const SimbodyModelSpec& spec,
                                      SimTK::ContactCliqueId tool_clique) {
  const robot::GripperModel& gripper = spec.config.gripper;
  const SimbodyWorldOptions& opt = spec.options;
  flange = SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Transform(), linkBody(),
                                      SimTK::Transform());
  flange_motion = SimTK::Motion::Steady(flange, SimTK::Vec6(0));
  wrist = SimTK::MobilizedBody::Pin(flange, SimTK::Transform(), linkBody(), SimTK::Transform());
  wrist_motion = SimTK::Motion::Steady(wrist, 0.0);

  const SimTK::ContactMaterial gel(opt.gel_stiffness, opt.dissipation, opt.roller_friction,
                                   opt.roller_friction);
  const robot::JointVector zero = robot::JointVector::Zero();
  for (Side side : kBothSides) {
    const int i = index(side);
    const double s = robot::sign(side);
    // The slide's x points away from the grasp centre on both sides, so q > 0 opens.
    const SimTK::Rotation outward(s > 0 ? 0.0 : SimTK::Pi, SimTK::ZAxis);
    finger[i] = SimTK::MobilizedBody::Slider(
        wrist, SimTK::Transform(outward, SimTK::Vec3(s * gripper.finger_offset, 0, 0)), linkBody(),
        SimTK::Transform(outward));
    finger_spring[i] =
        SimTK::Force::MobilityLinearSpring(forces, finger[i], SimTK::MobilizerQIndex(0),
                                           opt.finger_stiffness, spec.finger_setpoint[i]);
    SimTK::Force::MobilityLinearDamper(forces, finger[i], SimTK::MobilizerUIndex(0),
                                       opt.finger_damping);
    SimTK::Force::MobilityLinearStop(forces, finger[i], SimTK::MobilizerQIndex(0), kStopStiffness,
                                     kStopDissipation, gripper.limits.finger_min,
                                     gripper.limits.finger_max);

    const SimTK::Transform about_grasp_axis = pinFrame(SimTK::Vec3(1, 0, 0));
    pitch[i] = SimTK::MobilizedBody::Pin(finger[i], about_grasp_axis, linkBody(), about_grasp_axis);
    pitch_motion[i] = SimTK::Motion::Steady(pitch[i], 0.0);

    const SimTK::Transform about_roller_axis = pinFrame(SimTK::Vec3(0, 1, 0));
    SimTK::Body::Rigid shell = linkBody();
    sphere_y.clear();
    if (cylinder_rollers) {
      // Simbody's cylinder runs along its z; the roller axis is the shell's y.
      shell.addContactSurface(
          SimTK::Transform(SimTK::Rotation(-SimTK::Pi / 2, SimTK::XAxis), SimTK::Vec3(0)),
          SimTK::ContactSurface(SimTK::ContactGeometry::Cylinder(gripper.roller_radius), gel)
              .joinClique(tool_clique));
    } else {
      // Spheres of the roller's radius centred on the axis, one per equal segment of its
      // length: their outermost points trace the cylinder's contact line.
      const int n = opt.spheres_per_roller;
      for (int k = 0; k < n; ++k) {
        const double y = gripper.roller_length * ((k + 0.5) / n - 0.5);
        sphere_y.push_back(y);
        shell.addContactSurface(
            SimTK::Transform(SimTK::Vec3(0, y, 0)),
            SimTK::ContactSurface(SimTK::ContactGeometry::Sphere(gripper.roller_radius), gel)
                .joinClique(tool_clique));
      }
    }
    roller[i] = SimTK::MobilizedBody::Pin(pitch[i], about_roller_axis, shell, about_roller_axis);
    roll_motion[i] = SimTK::Motion::Steady(roller[i], 0.0);

    // At zero pitch the pitch body is aligned with the hand, so hand <- R is pitch <- R.
    const Eigen::Isometry3d hand_from_sensor = gripper.rollerFrame(side, zero);
    pitch_from_sensor[i] = toTransform(hand_from_sensor).R();
  }
}

void SimbodyModel::Impl::buildObject(const SimbodyModelSpec& spec, double object_mu) {
  const SimbodyWorldOptions& opt = spec.options;
  const MeshMassProperties props = meshMassProperties(spec.object_mesh, opt.object_density);
  SimTK::Mat33 inertia;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      inertia(r, c) = props.inertia_about_centroid(r, c);
  SimTK::Body::Rigid body(SimTK::MassProperties(
      props.mass, toVec3(props.centroid),
      SimTK::Inertia(inertia).shiftFromMassCenter(-toVec3(props.centroid), props.mass)));
  // The object is hard; the gel's softness lives in the contact pairs it forms, so the
  // object's own stiffness only needs to be large next to its partners'.
  const SimTK::ContactMaterial hard(100.0 * opt.fixture_stiffness, opt.dissipation, object_mu,
                                    object_mu);
  body.addContactSurface(
      SimTK::Transform(),
      SimTK::ContactSurface(SimTK::ContactGeometry::TriangleMesh(toPolygonalMesh(spec.object_mesh)),
                            hard, opt.gel_layer_thickness));
  object =
      SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
}

void SimbodyModel::Impl::buildFixtures(const SimbodyModelSpec& spec,
                                       SimTK::ContactCliqueId tool_clique, double object_mu) {
  const SimbodyWorldOptions& opt = spec.options;
  const double fixture_mu = partnerFriction(object_mu, opt.fixture_friction);
  const SimTK::ContactMaterial fixture(opt.fixture_stiffness, opt.dissipation, fixture_mu,
                                       fixture_mu);
  // A HalfSpace fills x > 0 of its frame; turning x to world -z puts the table's top, normal
  // +z, at the support surface's height.
  matter.Ground().updBody().addContactSurface(
      SimTK::Transform(SimTK::Rotation(SimTK::Pi / 2, SimTK::YAxis),
                       SimTK::Vec3(0, 0, spec.config.cell.support->height())),
      SimTK::ContactSurface(SimTK::ContactGeometry::HalfSpace(), fixture).joinClique(tool_clique));
  matter.Ground().updBody().addContactSurface(
      SimTK::Transform(),
      SimTK::ContactSurface(SimTK::ContactGeometry::TriangleMesh(toPolygonalMesh(spec.plate_mesh)),
                            fixture, opt.gel_layer_thickness)
          .joinClique(tool_clique));
}

void SimbodyModel::Impl::initialState(const SimbodyModelSpec& spec) {
  SimTK::State s = system.realizeTopology();
  roller_surface.assign(static_cast<std::size_t>(tracker.getNumSurfaces()), {-1, -1});
  for (Side side : kBothSides) {
    const int i = index(side);
    const int surfaces = cylinder_rollers ? 1 : static_cast<int>(sphere_y.size());
    for (int k = 0; k < surfaces; ++k) {
      const SimTK::ContactSurfaceIndex surface =
          tracker.getContactSurfaceIndex(roller[i].getMobilizedBodyIndex(), k);
      roller_surface[static_cast<std::size_t>(surface)] = {i, k};
    }
  }
  flange.setQToFitTransform(s, toTransform(spec.world_from_flange));
  for (Side side : kBothSides)
    finger[index(side)].setQ(s, spec.finger_position[index(side)]);
  object.setQToFitTransform(s, toTransform(spec.world_from_flange * spec.hand_from_object));
  system.realizeModel(s);
  integrator =
      std::make_unique<SimTK::CPodesIntegrator>(system, SimTK::CPodes::BDF, SimTK::CPodes::Newton);
  integrator->setAccuracy(spec.options.accuracy);
  integrator->setOrderLimit(spec.options.max_bdf_order);
  // Steps end exactly on the requested times so commands apply to the state they were
  // given in.
  integrator->setAllowInterpolation(false);
  integrator->initialize(s);
}

void SimbodyModel::Impl::build(const SimbodyModelSpec& spec) {
  SimTK::Force::UniformGravity(forces, matter, SimTK::Vec3(0, 0, -9.81));
  contact.setTransitionVelocity(spec.options.transition_velocity);
  // Rollers and fixtures never touch each other in this model (the arm keeps clear of the
  // table; see the world's notes), so one clique holds them all and only the object collides.
  const SimTK::ContactCliqueId tool_clique = SimTK::ContactSurface::createNewContactClique();
  cylinder_rollers = spec.options.roller_shape == "cylinder";
  if (cylinder_rollers)
    tracker.adoptContactTracker(new RollerMeshTracker(spec.config.gripper.roller_length));
  const double object_mu = spec.options.roller_friction;  // gel pairs get exactly this
  buildGripper(spec, tool_clique);
  buildObject(spec, object_mu);
  buildFixtures(spec, tool_clique, object_mu);
  initialState(spec);
}

SimbodyModel::SimbodyModel(const SimbodyModelSpec& spec) : impl_(std::make_unique<Impl>()) {
  impl_->build(spec);
}

SimbodyModel::~SimbodyModel() = default;

void SimbodyModel::setFlangeTwist(const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) {
  for (int k = 0; k < 3; ++k) {
    const double w = angular[k];
    const double v = linear[k];
    if (impl_->flange_motion.getOneRate(impl_->readState(), SimTK::MobilizerUIndex(k)) != w) {
      impl_->flange_motion.setOneRate(impl_->state(), SimTK::MobilizerUIndex(k), w);
      impl_->markChanged();
    }
    if (impl_->flange_motion.getOneRate(impl_->readState(), SimTK::MobilizerUIndex(3 + k)) != v) {
      impl_->flange_motion.setOneRate(impl_->state(), SimTK::MobilizerUIndex(3 + k), v);
      impl_->markChanged();
    }
  }
}

namespace {
void setSteadyRate(const SimTK::Motion::Steady& motion, SimTK::Integrator& integrator, double rate,
                   bool& changed) {
  if (motion.getOneRate(integrator.getAdvancedState(), SimTK::MobilizerUIndex(0)) != rate) {
    motion.setOneRate(integrator.updAdvancedState(), SimTK::MobilizerUIndex(0), rate);
    changed = true;
  }
}
}  // namespace

void SimbodyModel::setWristRate(double rate) {
  setSteadyRate(impl_->wrist_motion, *impl_->integrator, rate, impl_->commands_changed);
}

void SimbodyModel::setPitchRate(Side side, double rate) {
  setSteadyRate(impl_->pitch_motion[index(side)], *impl_->integrator, rate,
                impl_->commands_changed);
}

void SimbodyModel::setRollRate(Side side, double rate) {
  setSteadyRate(impl_->roll_motion[index(side)], *impl_->integrator, rate, impl_->commands_changed);
}

void SimbodyModel::setFingerSetpoint(Side side, double position) {
  auto& spring = impl_->finger_spring[index(side)];
  if (spring.getQZero(impl_->readState()) != position) {
    spring.setQZero(impl_->state(), position);
    impl_->markChanged();
  }
}

void SimbodyModel::advanceTo(double time) {
  if (impl_->commands_changed) {
    // New prescribed rates must be written into the state's u before the restart.
    impl_->system.realize(impl_->state(), SimTK::Stage::Time);
    impl_->system.prescribe(impl_->state());
    impl_->integrator->reinitialize(SimTK::Stage::Instance, false);
    impl_->commands_changed = false;
  }
  while (impl_->integrator->getTime() < time) {
    const auto status = impl_->integrator->stepTo(time);
    if (status == SimTK::Integrator::EndOfSimulation) break;
  }
}

double SimbodyModel::time() const {
  return impl_->readState().getTime();
}

robot::JointVector SimbodyModel::joints() const {
  const SimTK::State& s = impl_->readState();
  robot::JointVector q;
  q[robot::kWrist] = impl_->wrist.getQ(s);
  for (Side side : kBothSides) {
    const int i = index(side);
    q[robot::fingerJoint(side)] = impl_->finger[i].getQ(s);
    q[robot::pitchJoint(side)] = impl_->pitch[i].getQ(s);
    q[robot::rollJoint(side)] = impl_->roller[i].getQ(s);
  }
  return q;
}

Eigen::Isometry3d SimbodyModel::worldFromFlange() const {
  return toIsometry(impl_->flange.getBodyTransform(impl_->readState()));
}

Eigen::Isometry3d SimbodyModel::worldFromObject() const {
  return toIsometry(impl_->object.getBodyTransform(impl_->readState()));
}

Eigen::Isometry3d SimbodyModel::worldFromRoller(Side side) const {
  const int i = index(side);
  const SimTK::Transform world_from_pitch = impl_->pitch[i].getBodyTransform(impl_->readState());
  return toIsometry(world_from_pitch *
                    SimTK::Transform(impl_->pitch_from_sensor[i], SimTK::Vec3(0)));
}

Eigen::Vector3d SimbodyModel::objectAngularVelocityInWorld() const {
  return toEigen(impl_->object.getBodyAngularVelocity(impl_->readState()));
}

std::vector<RollerContact> SimbodyModel::rollerContacts() const {
  const SimTK::State& s = impl_->readState();
  const SimTK::ContactSnapshot& active = impl_->tracker.getActiveContacts(s);
  std::vector<RollerContact> out;
  const int count = impl_->contact.getNumContactForces(s);
  for (int n = 0; n < count; ++n) {
    const SimTK::ContactForce& force = impl_->contact.getContactForce(s, n);
    const SimTK::Contact& pair = active.getContactById(force.getContactId());
    const auto roller1 = impl_->roller_surface.at(static_cast<std::size_t>(pair.getSurface1()));
    const auto roller2 = impl_->roller_surface.at(static_cast<std::size_t>(pair.getSurface2()));
    // Rollers only ever touch the object (one clique), so one side of a roller pair is it.
    if (roller1.first < 0 && roller2.first < 0) continue;
    const auto [i, k] = roller1.first >= 0 ? roller1 : roller2;
    const SimTK::Vec3 on_surface2 = force.getForceOnSurface2()[1];
    const SimTK::Vec3 on_object = roller1.first >= 0 ? on_surface2 : SimTK::Vec3(-on_surface2);
    const SimTK::Vec3 p = force.getContactPoint();
    const SimTK::MobilizedBody& shell = impl_->roller[static_cast<std::size_t>(i)];
    // The surface normal points away from the sphere's centre, or from the cylinder's axis.
    const double centre_y = impl_->cylinder_rollers
                                ? shell.findStationAtGroundPoint(s, p)[1]
                                : impl_->sphere_y.at(static_cast<std::size_t>(k));
    const SimTK::Vec3 centre = shell.findStationLocationInGround(s, SimTK::Vec3(0, centre_y, 0));
    const SimTK::UnitVec3 normal(p - centre);
    const SimTK::Vec3 relative =
        shell.findStationVelocityInGround(s, shell.findStationAtGroundPoint(s, p)) -
        impl_->object.findStationVelocityInGround(s, impl_->object.findStationAtGroundPoint(s, p));
    RollerContact c;
    c.side = i == 0 ? Side::kLeft : Side::kRight;
    c.sphere = k;
    c.point = toEigen(p);
    c.normal = toEigen(normal);
    c.normal_force = SimTK::dot(on_object, normal);
    const SimTK::Vec3 tangential = on_object - c.normal_force * normal;
    c.tangential = toEigen(tangential);
    c.tangential_force = tangential.norm();
    c.slip = toEigen(relative - SimTK::dot(relative, normal) * normal);
    out.push_back(c);
  }
  return out;
}

}  // namespace tactex::sim
