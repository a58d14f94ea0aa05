#include "tactex/control/approach_planner.hpp"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "fcl_mesh.hpp"
#include "tactex/geometry/mesh_primitives.hpp"

namespace tactex::control {
namespace {

const Eigen::IOFormat kVectorFormat(Eigen::StreamPrecision, Eigen::DontAlignCols, ", ", ", ");

namespace ob = ompl::base;
namespace og = ompl::geometric;

ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& si) {
  if (name == "RRTConnect") return std::make_shared<og::RRTConnect>(si);
  if (name == "RRT") return std::make_shared<og::RRT>(si);
  if (name == "RRTstar") return std::make_shared<og::RRTstar>(si);
  if (name == "BiTRRT") return std::make_shared<og::BiTRRT>(si);
  if (name == "PRM") return std::make_shared<og::PRM>(si);
  if (name == "PRMstar") return std::make_shared<og::PRMstar>(si);
  if (name == "LazyPRM") return std::make_shared<og::LazyPRM>(si);
  if (name == "KPIECE1") return std::make_shared<og::KPIECE1>(si);
  if (name == "BKPIECE1") return std::make_shared<og::BKPIECE1>(si);
  if (name == "LBKPIECE1") return std::make_shared<og::LBKPIECE1>(si);
  if (name == "EST") return std::make_shared<og::EST>(si);
  if (name == "SBL") return std::make_shared<og::SBL>(si);
  return nullptr;
}

Eigen::Isometry3d toPose(const ob::State* state) {
  const auto* se3 = state->as<ob::SE3StateSpace::StateType>();
  const auto& rotation = se3->rotation();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(rotation.w, rotation.x, rotation.y, rotation.z)
                      .normalized()
                      .toRotationMatrix();
  pose.translation() << se3->getX(), se3->getY(), se3->getZ();
  return pose;
}

void fromPose(const Eigen::Isometry3d& pose, ob::State* state) {
  auto* se3 = state->as<ob::SE3StateSpace::StateType>();
  se3->setXYZ(pose.translation().x(), pose.translation().y(), pose.translation().z());
  const Eigen::Quaterniond q(pose.linear());
  se3->rotation().w = q.w();
  se3->rotation().x = q.x();
  se3->rotation().y = q.y();
  se3->rotation().z = q.z();
}

// OMPL draws the seed of every sampler and planner from one process-wide generator. Re-seeding
// it before this plan builds any OMPL object makes the plan a function of the caller's
// generator alone, also when earlier plans ran in the same process. OMPL reports such a
// re-seed as an error; here it is intended, so its logging is muted for the call.
void seedOmplFrom(std::mt19937_64& rng) {
  const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(rng() % 0x7ffffffeU) + 1U);
  ompl::msg::setLogLevel(level);
}

// m above the margin where a validity check's distance query starts (see keepsMargin): far
// above the rounding of FCL's bounding-volume distances, far below any margin.
constexpr double kDistanceSlack = 1e-9;

// The largest distance of a vertex from the hand frame's origin.
double maximumReach(const geometry::TriangleMesh& moving) {
  return moving.vertices.colwise().norm().maxCoeff();
}

}  // namespace

struct ApproachPlanner::Impl {
  std::vector<std::string> names;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> fixtures;

  std::string firstHit(fcl::CollisionObjectd& moving, const Eigen::Isometry3d& pose) const {
    place(moving, pose);
    for (std::size_t i = 0; i < fixtures.size(); ++i) {
      fcl::CollisionRequestd request;
      fcl::CollisionResultd result;
      fcl::collide(&moving, fixtures[i].get(), request, result);
      if (result.isCollision()) return names[i];
    }
    return {};
  }

  // True when the moving geometry at `pose` is at least `margin` away from every fixture.
  bool keepsMargin(fcl::CollisionObjectd& moving, const Eigen::Isometry3d& pose,
                   double margin) const {
    place(moving, pose);
    for (const auto& fixture : fixtures) {
      // Bounding boxes far enough apart settle it: most samples are nowhere near a fixture,
      // and the exact mesh distance is the planner's dominant cost.
      if (moving.getAABB().distance(fixture->getAABB()) >= margin) continue;
      // Only "closer than the margin" matters, not the distance itself: starting FCL's best
      // distance just above the margin makes its traversal skip every pair of bounding volumes
      // farther apart, where from infinity it would descend toward the true minimum. A triangle
      // pair closer than the margin is found as before (its bounding volumes lie well inside
      // the start), so the answer is the same.
      fcl::DistanceRequestd request;
      fcl::DistanceResultd result(margin + kDistanceSlack);
      fcl::distance(&moving, fixture.get(), request, result);
      if (result.min_distance < margin) return false;
    }
    return true;
  }

  // Moves the moving geometry's object to `pose`. One object serves every check of a plan:
  // building one (FCL recomputes the mesh's local bounding box) would cost a pass over the
  // vertices per check; its world box is recomputed here as the constructor would.
  static void place(fcl::CollisionObjectd& moving, const Eigen::Isometry3d& pose) {
    moving.setTransform(detail::toFcl(pose));
    moving.computeAABB();
  }
};

const std::vector<std::string>& approachPlannerNames() {
  static const std::vector<std::string> names{"RRTConnect", "RRT",       "RRTstar", "BiTRRT",
                                              "PRM",        "PRMstar",   "LazyPRM", "KPIECE1",
                                              "BKPIECE1",   "LBKPIECE1", "EST",     "SBL"};
  return names;
}

const robot::ParameterList<ApproachOptions>& ApproachOptions::parameters() {
  using robot::ValueRange;
  using O = ApproachOptions;
  static const robot::ParameterList<O> list = [] {
    robot::ParameterList<O> built("ApproachOptions");
    built.choice("planner", &O::planner, approachPlannerNames(), "OMPL planner")
        .real("time_limit", &O::time_limit, "s", ValueRange::positive(),
              "planning time before giving up")
        .boolean("simplify", &O::simplify, "shortcut and smooth the found path")
        .real("clearance_margin", &O::clearance_margin, "m", ValueRange::positive(),
              "distance every checked pose keeps from the fixtures");
    return built;
  }();
  return list;
}

void ApproachOptions::validate() const {
  parameters().validate(*this);
  if (workspace.isEmpty() || !workspace.min().allFinite() || !workspace.max().allFinite()) {
    std::ostringstream message;
    message << "ApproachOptions.workspace = (" << workspace.min().format(kVectorFormat) << ") to ("
            << workspace.max().format(kVectorFormat)
            << ") m, expected a finite box with min below max";
    throw robot::InvalidParameter(message.str());
  }
}

double ApproachPath::translationLength() const {
  double length = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    length += (waypoints[i].translation() - waypoints[i - 1].translation()).norm();
  }
  return length;
}

geometry::TriangleMesh handCollisionMesh(const robot::GripperModel& model,
                                         const robot::JointVector& joints) {
  // Rollers as boxes 2r across and one roller length long around each roller frame, and a
  // palm spanning both fingers above the rollers (toward +z, the wrist).
  geometry::TriangleMesh hand;
  auto append = [&hand](const geometry::TriangleMesh& part) {
    const int offset = hand.vertexCount();
    hand.vertices.conservativeResize(3, offset + part.vertexCount());
    hand.vertices.rightCols(part.vertexCount()) = part.vertices;
    hand.faces.conservativeResize(3, hand.faceCount() + part.faceCount());
    hand.faces.rightCols(part.faceCount()) = part.faces.array() + offset;
  };
  const double r = model.roller_radius;
  for (robot::Side side : robot::kBothSides) {
    append(geometry::boxMesh(Eigen::Vector3d(2 * r, model.roller_length, 2 * r))
               .transformed(model.rollerFrame(side, joints)));
  }
  const double span = 2.0 * (model.finger_offset + joints[robot::kRightFinger]) + 2.0 * r;
  Eigen::Isometry3d palm = Eigen::Isometry3d::Identity();
  palm.translation() << 0.0, 0.0, r + 0.03;
  append(geometry::boxMesh(Eigen::Vector3d(std::max(span, 2 * r), model.roller_length, 0.04))
             .transformed(palm));
  return hand;
}

ApproachPlanner::ApproachPlanner(
    const std::vector<std::pair<std::string, geometry::TriangleMesh>>& fixtures)
    : impl_(new Impl) {
  try {
    for (auto& [name, mesh] : fixtures) {
      impl_->names.push_back(name);
      impl_->fixtures.push_back(std::make_unique<fcl::CollisionObjectd>(
          detail::toFclMesh(mesh, ("fixture " + name).c_str()), fcl::Transform3d::Identity()));
    }
  } catch (...) {
    delete impl_;
    throw;
  }
}

ApproachPlanner::~ApproachPlanner() {
  delete impl_;
}

std::string ApproachPlanner::collidingFixture(const geometry::TriangleMesh& moving,
                                              const Eigen::Isometry3d& pose) const {
  fcl::CollisionObjectd object(detail::toFclMesh(moving, "hand and object"));
  return impl_->firstHit(object, pose);
}

bool ApproachPlanner::keepsMargin(const geometry::TriangleMesh& moving,
                                  const Eigen::Isometry3d& pose, double margin) const {
  if (!(margin > 0.0)) {
    throw std::invalid_argument("ApproachPlanner::keepsMargin: margin = " + std::to_string(margin) +
                                " m, expected > 0");
  }
  fcl::CollisionObjectd object(detail::toFclMesh(moving, "hand and object"));
  return impl_->keepsMargin(object, pose, margin);
}

ApproachPlanOutcome ApproachPlanner::plan(const geometry::TriangleMesh& moving,
                                          const Eigen::Isometry3d& start,
                                          const Eigen::Isometry3d& goal,
                                          const ApproachOptions& options,
                                          std::mt19937_64& rng) const {
  seedOmplFrom(rng);
  options.validate();
  // One FCL object for every check of this plan (see Impl::place); the planners named in
  // approachPlannerNames() check states on the calling thread, one at a time.
  fcl::CollisionObjectd moving_object(detail::toFclMesh(moving, "hand and object"));
  struct Endpoint {
    const Eigen::Isometry3d& pose;
    const char* name;
    ApproachPlanResult blocked;
  };
  const Endpoint endpoints[] = {{start, "start", ApproachPlanResult::kStartBlocked},
                                {goal, "goal", ApproachPlanResult::kGoalBlocked}};
  for (const Endpoint& end : endpoints) {
    if (!end.pose.matrix().allFinite() || !options.workspace.contains(end.pose.translation())) {
      std::ostringstream message;
      message << "approach " << end.name << " at (" << end.pose.translation().format(kVectorFormat)
              << ") m lies outside ApproachOptions.workspace";
      throw std::invalid_argument(message.str());
    }
  }
  ApproachPlanOutcome outcome;
  for (const Endpoint& end : endpoints) {
    const std::string hit = impl_->firstHit(moving_object, end.pose);
    if (!hit.empty()) {
      outcome.result = end.blocked;
      outcome.reason = std::string("approach ") + end.name + " pose collides with " + hit;
      return outcome;
    }
    if (!impl_->keepsMargin(moving_object, end.pose, options.clearance_margin)) {
      std::ostringstream reason;
      reason << "approach " << end.name << " pose is closer than the clearance margin ("
             << options.clearance_margin << " m) to a fixture";
      outcome.result = end.blocked;
      outcome.reason = reason.str();
      return outcome;
    }
  }

  auto space = std::make_shared<ob::SE3StateSpace>();
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(i, options.workspace.min()[i]);
    bounds.setHigh(i, options.workspace.max()[i]);
  }
  space->setBounds(bounds);
  og::SimpleSetup setup(space);
  setup.setStateValidityChecker([this, &moving_object, &options](const ob::State* state) {
    return impl_->keepsMargin(moving_object, toPose(state), options.clearance_margin);
  });
  // OMPL's SO(3) distance is half the rotation angle, so weighting it by twice the reach of the
  // hand makes the SE(3) distance bound how far any point of the hand moves; one margin per
  // motion check then keeps the motion between checks inside the margin (see ApproachOptions).
  space->setSubspaceWeight(1, 2.0 * maximumReach(moving));
  setup.getSpaceInformation()->setStateValidityCheckingResolution(options.clearance_margin /
                                                                  space->getMaximumExtent());
  ob::ScopedState<ob::SE3StateSpace> start_state(space), goal_state(space);
  fromPose(start, start_state.get());
  fromPose(goal, goal_state.get());
  setup.setStartAndGoalStates(start_state, goal_state);
  setup.setPlanner(makePlanner(options.planner, setup.getSpaceInformation()));
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);

  const auto begin = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = setup.solve(options.time_limit);
  outcome.planning_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    std::ostringstream reason;
    reason << "approach planning failed: " << options.planner << " found no collision-free path"
           << " to the pre-insertion pose in " << options.time_limit
           << " s (status: " << status.asString() << "); the goal may be enclosed by fixtures";
    outcome.result = ApproachPlanResult::kNoPath;
    outcome.reason = reason.str();
    return outcome;
  }
  if (options.simplify) setup.simplifySolution();
  ApproachPath path;
  path.planner = options.planner;
  path.planning_seconds = outcome.planning_seconds;
  og::PathGeometric& solution = setup.getSolutionPath();
  for (std::size_t i = 0; i < solution.getStateCount(); ++i) {
    path.waypoints.push_back(toPose(solution.getState(i)));
  }
  std::ostringstream reason;
  reason << "found: " << path.waypoints.size() << " waypoints, " << path.translationLength()
         << " m of translation, " << outcome.planning_seconds << " s of planning";
  outcome.result = ApproachPlanResult::kFound;
  outcome.reason = reason.str();
  outcome.path = std::move(path);
  return outcome;
}

}  // namespace tactex::control
