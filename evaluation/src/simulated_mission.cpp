// EVALUATION code: reads the simulator's truth, after the tree has finished (see the header).
#include "tactex/evaluation/simulated_mission.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "tactex/estimation/reconstruction/tactile_object_sensing.hpp"
#include "tactex/evaluation/paper_mode_mission.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/nodes/register_insertion_nodes.hpp"
#include "tactex/sim/ideal_object_sensing.hpp"
#include "tactex/sim/kinematic_world.hpp"
#include "tactex/sim/simbody_world.hpp"

namespace tactex::evaluation {
namespace {

using Clock = std::chrono::steady_clock;

// The kinematic world holds the object this far below the roller axes whatever it does, so
// that it can enter a hole before the rollers reach the plate.
constexpr double kHangBelowAxes = 0.015;

// One world of either kind behind the same two accessors.
struct SimulatedWorld {
  std::unique_ptr<sim::KinematicWorld> kinematic;
  std::unique_ptr<sim::SimbodyWorld> dynamic;
  robot::RollerGrasper& grasper() { return kinematic ? kinematic->grasper() : dynamic->grasper(); }
  const sim::Oracle& oracle() const { return kinematic ? kinematic->oracle() : dynamic->oracle(); }
};

SimulatedWorld makeWorld(const MissionSpec& spec, const robot::WorkCell& cell) {
  sim::WorldConfig config;
  config.cell = cell;
  config.seed = spec.seed;
  config.slip.fraction = spec.slip;
  config.encoder_noise_sigma = spec.encoder_noise;
  config.depth_noise_sigma = spec.depth_noise;
  const Eigen::Quaterniond in_hand = initialGraspInHand(spec.grasp);
  SimulatedWorld world;
  if (spec.mode == SensingMode::kDynamic) {
    // Simbody's object starts with its centroid on the grasp line (the options' default). Rolling
    // turns it about that line, so a centroid held below it puts an off-centre chord between the
    // rollers, which narrows and tilts as the object turns until the squeeze presses it out:
    // object 0 fell out 1.3 s into its first roll with 15 mm, object 3 out of its first grasp
    // (docs/results/simbody_mission.md).
    sim::SimbodyWorldOptions options;
    world.dynamic = std::make_unique<sim::SimbodyWorld>(config, spec.task.mesh, in_hand, options);
  } else {
    sim::KinematicOptions options;
    options.hang_below_axes = kHangBelowAxes;
    world.kinematic =
        std::make_unique<sim::KinematicWorld>(config, options, spec.task.mesh, in_hand);
  }
  return world;
}

std::unique_ptr<robot::ObjectSensing> makeSensing(const MissionSpec& spec,
                                                  const SimulatedWorld& world,
                                                  const robot::GripperModel& model) {
  if (spec.mode == SensingMode::kIdeal) {
    sim::IdealSensingOptions options;
    options.noise_sigma = spec.cloud_noise;
    options.seed = spec.seed ^ 0x5eed1deaULL;
    return std::make_unique<sim::IdealObjectSensing>(world.oracle(), model, options);
  }
  return std::make_unique<estimation::TactileObjectSensing>(model);
}

// What the outcome needs from the mission's events.
class MissionTrace final : public nodes::MissionListener {
 public:
  void failed(const std::string& node, const std::string& reason) override {
    failed_node = node;
    failure_reason = reason;
  }
  void beliefUpdated(int /*step*/, const estimation::ShapeBelief& belief_in) override {
    belief = std::make_shared<const estimation::ShapeBelief>(belief_in);
  }
  void scored(int /*step*/, const estimation::OrientationScores& scores, int best_in) override {
    best = best_in;
    best_fit_probability = scores.fit_probability[best_in];
  }
  std::string failed_node;
  std::string failure_reason;
  std::shared_ptr<const estimation::ShapeBelief> belief;
  int best = -1;
  double best_fit_probability = 0.0;
};

// Wall time per stage: the interval before each leaf's transition belongs to that leaf (its
// tick ran in it), so synchronous nodes, which go from IDLE to SUCCESS in one tick, count too.
class StageClock {
 public:
  void observe(const bt::Transition& transition) {
    const bt::NodeKind kind = transition.node->kind();
    if (kind == bt::NodeKind::kAction || kind == bt::NodeKind::kCondition) {
      const double seconds = std::chrono::duration<double>(transition.time - last_).count();
      seconds_[stageOf(transition.node->registrationId())] += seconds;
    }
    last_ = transition.time;
  }
  void start() { last_ = Clock::now(); }
  [[nodiscard]] const StageSeconds& seconds() const { return seconds_; }

 private:
  Clock::time_point last_ = Clock::now();
  StageSeconds seconds_;
};

}  // namespace

const char* toString(SensingMode mode) {
  switch (mode) {
    case SensingMode::kDynamic:
      return "dynamic";
    case SensingMode::kKinematic:
      return "kinematic";
    case SensingMode::kIdeal:
      return "ideal";
  }
  return "unknown";
}

SensingMode parseSensingMode(const std::string& text) {
  if (text == "dynamic") return SensingMode::kDynamic;
  if (text == "kinematic") return SensingMode::kKinematic;
  if (text == "ideal") return SensingMode::kIdeal;
  throw std::invalid_argument("unknown simulation mode '" + text +
                              "', expected one of: dynamic, kinematic, ideal");
}

void MissionSpec::validate() const {
  if (!std::filesystem::is_regular_file(tree_path)) {
    throw std::invalid_argument("tree file '" + tree_path + "' does not exist");
  }
  const int grasps = static_cast<int>(estimation::initialSections().size());
  if (grasp < 0 || grasp >= grasps) {
    throw std::invalid_argument("grasp " + std::to_string(grasp) + " out of range, expected 0.." +
                                std::to_string(grasps - 1));
  }
  const auto check_noise = [](const char* name, double value) {
    if (!std::isfinite(value) || value < 0.0) {
      std::ostringstream message;
      message << name << " = " << value << ", expected a finite value >= 0";
      throw std::invalid_argument(message.str());
    }
  };
  check_noise("depth noise", depth_noise);
  check_noise("encoder noise", encoder_noise);
  check_noise("cloud noise", cloud_noise);
  if (!(slip >= 0.0 && slip < 1.0)) {
    throw std::invalid_argument("slip = " + std::to_string(slip) + ", expected in [0, 1)");
  }
  if (!(success_error > 0.0)) {
    throw std::invalid_argument("success error must be > 0 m");
  }
  if (!(max_wall_seconds >= 0.0)) {
    throw std::invalid_argument("time limit = " + std::to_string(max_wall_seconds) +
                                " s, expected >= 0 (0: none)");
  }
  if (task.mesh.vertexCount() == 0) throw std::invalid_argument("the task has no object mesh");
}

std::string stageOf(const std::string& id) {
  static const std::map<std::string, std::string> stages{
      {"Grasp", "grasp"},
      {"ExploreSection", "exploration"},
      {"GraspHeld", "grasp"},
      {"UpdateBelief", "belief"},
      {"ScoreOrientations", "scoring"},
      {"SelectSection", "scoring"},
      {"FitLikely", "scoring"},
      {"TrulyFits", "scoring"},
      {"PlanReorientation", "reorientation"},
      {"ReorientWithSurfacePress", "reorientation"},
      {"PlanApproach", "insertion"},
      {"CheckClearance", "insertion"},
      {"Insert", "insertion"}};
  const auto it = stages.find(id);
  return it == stages.end() ? "other" : it->second;
}

std::string MissionOutcome::summary() const {
  std::ostringstream line;
  line << (success ? "SUCCESS" : "FAILURE") << " (" << mode << "): tree "
       << bt::toString(tree_status) << " after " << steps << " steps";
  if (timed_out) line << " (halted: out of time)";
  if (achieved_error >= 0.0) line << ", insertion error " << achieved_error * 1e3 << " mm";
  if (chosen_error >= 0.0) line << " (chosen orientation's " << chosen_error * 1e3 << " mm)";
  line << ", fit probability " << best_fit_probability << ", " << wall_seconds << " s wall";
  if (!success && !failure_reason.empty()) {
    line << "; last failure in " << failure_stage << " (" << failed_node << "): " << failure_reason;
  }
  return line.str();
}

MissionOutcome runSimulatedMission(const MissionSpec& spec) {
  spec.validate();
  const auto started = Clock::now();
  robot::WorkCell cell = robot::WorkCell::standard();
  cell.plate->hole = spec.task.hole;
  const auto scorer = spec.scorer ? spec.scorer : paperModeScorerModel(spec.task);

  SimulatedWorld world = makeWorld(spec, cell);
  const robot::GripperModel model = world.grasper().model();
  const std::unique_ptr<robot::ObjectSensing> sensing = makeSensing(spec, world, model);
  robot::ObservedGrasper grasper(world.grasper(), *sensing);
  sensing->observe(world.grasper().latest());

  nodes::MissionContext context;
  context.grasper = &grasper;
  context.sensing = sensing.get();
  context.cell = cell;
  context.scorer = scorer;
  context.rng.seed(spec.seed);
  const auto trace = std::make_shared<MissionTrace>();
  context.log.add(trace);
  for (const auto& listener : spec.listeners)
    context.log.add(listener);
  context.requireComplete();

  bt::Factory factory;
  nodes::registerInsertionNodes(factory, context);
  const MissionTruth truth(world.oracle(), *sensing, spec.task, *scorer);
  if (spec.prepare) spec.prepare(factory, truth, context.log);
  bt::Tree tree = factory.createTreeFromFile(spec.tree_path);
  StageClock stages;
  tree.context().addObserver([&stages](const bt::Transition& t) { stages.observe(t); });
  std::shared_ptr<void> attachment;
  if (spec.attach_to_tree) attachment = spec.attach_to_tree(tree);
  const double sim_start = world.grasper().latest().time;
  stages.start();

  MissionOutcome outcome;
  outcome.mode = toString(spec.mode);
  if (spec.max_wall_seconds > 0.0) {
    // Ticks in small batches so that the clock is read often but not on every tick.
    constexpr std::uint64_t kTicksBetweenChecks = 16;
    const auto deadline = started + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(spec.max_wall_seconds));
    do {
      outcome.tree_status =
          tree.tickWhileRunning(std::chrono::milliseconds(0), kTicksBetweenChecks);
    } while (outcome.tree_status == bt::NodeStatus::kRunning && Clock::now() < deadline);
    if (outcome.tree_status == bt::NodeStatus::kRunning) {
      tree.haltTree();
      outcome.timed_out = true;
    }
  } else {
    outcome.tree_status = tree.tickWhileRunning(std::chrono::milliseconds(0));
  }
  robot::stopAllMotion(grasper);
  attachment.reset();

  outcome.steps = context.log.step();
  outcome.best_orientation = trace->best;
  outcome.best_fit_probability = trace->best_fit_probability;
  outcome.failed_node = trace->failed_node;
  outcome.failure_reason = trace->failure_reason;
  if (!trace->failed_node.empty()) {
    // Node names default to their IDs; a renamed node keeps its stage through its ID.
    tree.visitNodes([&](bt::TreeNode& node) {
      if (node.name() == trace->failed_node) outcome.failure_stage = stageOf(node.registrationId());
    });
  }
  outcome.belief = trace->belief;
  outcome.stage_seconds = stages.seconds();
  outcome.simulated_seconds = world.grasper().latest().time - sim_start;

  // ---- the truth, now that the tree is done ----
  const sim::Oracle& oracle = world.oracle();
  outcome.estimated_from_true = truth.estimatedFromTrue();
  const robot::HolePlate& plate = *cell.plate;
  // The nodes put the belief's centre on the hole axis (as the scorer assumes), not the true
  // centroid: MissionTruth judges the object placed that way.
  const Eigen::Matrix3d plate_from_object =
      plate.pose.rotation().transpose() * oracle.objectPose().rotation();
  std::optional<Eigen::Vector3d> centre;
  if (outcome.belief) centre = outcome.belief->centre();
  outcome.achieved_error = truth.errorIn(plate_from_object, centre);
  if (trace->best >= 0) outcome.chosen_error = truth.candidateError(trace->best, centre);
  if (auto* tactile = dynamic_cast<estimation::TactileObjectSensing*>(sensing.get())) {
    outcome.cloud = tactile->reconstructor().cloud();
  } else if (outcome.belief) {
    outcome.cloud = outcome.belief->directions();
    outcome.cloud = (outcome.belief->directions().array().rowwise() *
                     outcome.belief->radii().transpose().array())
                        .matrix();
    outcome.cloud.colwise() += outcome.belief->centre();
  }
  outcome.success = outcome.tree_status == bt::NodeStatus::kSuccess &&
                    outcome.achieved_error < spec.success_error;
  outcome.wall_seconds = std::chrono::duration<double>(Clock::now() - started).count();
  return outcome;
}

}  // namespace tactex::evaluation
