// Embedding tactex in an assembly workflow. Three different parts arrive, each to go into its
// own fixture hole; the cell runs one behavior tree per part (examples/trees/assembly_cell.xml)
// through the tactex insertion nodes, with a node of its own, ReportPart, registered beside
// them in the same factory to record each part in the cell's production log.
//
// The station is simulated: the kinematic world holds the part in the grasp, and the sensing is
// the idealized one (sim::IdealObjectSensing, the paper's protocol: true surface points of each
// explored section). A real cell would pass its own robot::RollerGrasper and a
// estimation::TactileObjectSensing instead; the tree and the nodes would stay as they are.
//
// After each tree has finished, the cell reads the true insertion error from the simulator's
// oracle. That number is EVALUATION, printed beside what the robot reported; the tree never
// sees it.
//
// Usage: tactex_example_assembly_cell [TREE.xml]
#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "tactex/estimation/belief/direction_grid.hpp"
#include "tactex/estimation/scoring/acquisition.hpp"
#include "tactex/estimation/scoring/fit_scorer_model.hpp"
#include "tactex/estimation/scoring/orientation_grid.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/nodes/mission_context.hpp"
#include "tactex/nodes/mission_values.hpp"
#include "tactex/nodes/register_insertion_nodes.hpp"
#include "tactex/robot/insertion_tolerance.hpp"
#include "tactex/robot/observed_grasper.hpp"
#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/ideal_object_sensing.hpp"
#include "tactex/sim/insertion_error.hpp"
#include "tactex/sim/kinematic_world.hpp"

namespace {

namespace bt = tactex::bt;
namespace nodes = tactex::nodes;
namespace sim = tactex::sim;
using Clock = std::chrono::steady_clock;

// The cell's work order: each part is one of the simulator's canonical insertion tasks (an
// object and the hole cut for it), presented by the feeder with one of its sections under the
// rollers (an index into estimation::initialSections()).
struct PartOrder {
  std::string name;
  int task = 0;
  int grasp = 0;
};

// What the cell keeps of each part; ReportPart writes it from the tree's blackboard.
struct PartRecord {
  std::string part;
  bool inserted = false;
  int steps = 0;
  double fit_probability = 0.0;
  std::string reason;
};

// The cell's own node, registered beside the insertion nodes: it records the part's outcome in
// the cell's production log (a real cell would send it on to its line controller here).
void registerCellNodes(bt::Factory& factory, std::vector<PartRecord>& log) {
  factory.registerSimpleAction(
      "ReportPart",
      [&log](bt::TreeNode& self) {
        PartRecord record;
        record.part = self.requireInput<std::string>("part");
        record.inserted = self.requireInput<bool>("inserted");
        record.steps = self.requireInput<int>("steps");
        record.fit_probability = self.requireInput<double>("fit_probability");
        record.reason = self.requireInput<std::string>("reason");
        log.push_back(record);
        return bt::NodeStatus::kSuccess;
      },
      {bt::Required(bt::InputPort<std::string>("part", "the part's name")),
       bt::Required(bt::InputPort<bool>("inserted", "the tree inserted the part")),
       bt::InputPort<int>("steps", "0", "exploration steps taken"),
       bt::InputPort<double>("fit_probability", "0", "the belief's last best fit probability"),
       bt::InputPort<std::string>("reason", "", "the last node's account of what it did")});
}

// The object hangs this far below the roller axes, so that it can enter a hole before the
// rollers reach the plate.
constexpr double kHangBelowAxes = 0.015;

// The insertion station with one part in the grasp: the simulated world, the sensing, and the
// mission context that the insertion nodes drive. The members depend on each other in the
// order they are declared.
class Station {
 public:
  Station(const sim::InsertionTask& task, int grasp, std::uint64_t seed)
      : task_(task), world_(makeWorld(task, grasp, seed)) {
    // Each random stream (the world's noise, the sensing's samples, the nodes' draws) gets its
    // own seed, derived from the part's.
    sim::IdealSensingOptions sensing_options;
    sensing_options.seed = seed ^ 0x5e45e45eULL;
    sensing_ = std::make_unique<sim::IdealObjectSensing>(
        world_->oracle(), world_->grasper().model(), sensing_options);
    grasper_ = std::make_unique<tactex::robot::ObservedGrasper>(world_->grasper(), *sensing_);
    sensing_->observe(world_->grasper().latest());

    context_.grasper = grasper_.get();
    context_.sensing = sensing_.get();
    context_.cell = cellFor(task);
    // The scoring model is built for this part's hole: 64 x 32 sample directions, the default
    // tilt grid of candidate orientations.
    context_.scorer = std::make_shared<const tactex::estimation::FitScorerModel>(
        task.hole,
        std::make_shared<const tactex::estimation::DirectionGrid>(
            tactex::estimation::DirectionGrid::latLong(64, 32)),
        tactex::estimation::OrientationGrid::tiltGrid());
    context_.rng.seed(seed ^ 0x40de5ULL);
    context_.requireComplete();
  }

  nodes::MissionContext& context() { return context_; }
  void stop() { tactex::robot::stopAllMotion(*grasper_); }

  // EVALUATION, from the simulator's truth: by how much the part, in the orientation it is in
  // now, misses its hole (0 when it fits). The nodes put the belief's centre on the hole axis,
  // so the true mesh is placed that way; with ideal sensing that centre is the true centroid.
  [[nodiscard]] double trueInsertionError(const nodes::BeliefHandle& belief) const {
    const sim::Oracle& oracle = world_->oracle();
    const Eigen::Isometry3d estimated_from_true =
        sensing_->objectInHand().inverse() * oracle.objectInHand();
    tactex::geometry::TriangleMesh placed = task_.mesh;
    if (belief) placed.vertices.colwise() -= estimated_from_true.inverse() * belief->centre();
    sim::InsertionErrorEvaluator truth(placed, task_.hole);
    return truth.insertionError(context_.cell.plate->pose.rotation().transpose() *
                                oracle.objectPose().rotation());
  }

 private:
  static tactex::robot::WorkCell cellFor(const sim::InsertionTask& task) {
    tactex::robot::WorkCell cell = tactex::robot::WorkCell::standard();
    cell.plate->hole = task.hole;
    return cell;
  }

  static std::unique_ptr<sim::KinematicWorld> makeWorld(const sim::InsertionTask& task, int grasp,
                                                        std::uint64_t seed) {
    sim::WorldConfig config;
    config.cell = cellFor(task);
    config.seed = seed;
    sim::KinematicOptions options;
    options.hang_below_axes = kHangBelowAxes;
    // initialSections() puts the section's axis along world z; at zero pitch the rollers turn
    // the object about hand y, and Rx(-pi/2) takes z to y.
    const auto sections = tactex::estimation::initialSections();
    const Eigen::Quaterniond in_hand =
        (Eigen::Quaterniond(Eigen::AngleAxisd(-M_PI / 2.0, Eigen::Vector3d::UnitX())) *
         sections.at(static_cast<std::size_t>(grasp)).orientation)
            .normalized();
    return std::make_unique<sim::KinematicWorld>(config, options, task.mesh, in_hand);
  }

  sim::InsertionTask task_;
  std::unique_ptr<sim::KinematicWorld> world_;
  std::unique_ptr<sim::IdealObjectSensing> sensing_;
  std::unique_ptr<tactex::robot::ObservedGrasper> grasper_;
  nodes::MissionContext context_;
};

// A true insertion error below this counts as inserted (the bound the holes are unique by).
constexpr double kSuccessError = tactex::robot::kInsertionTolerance;  // m

int runCell(const std::string& tree_path) {
  const std::vector<PartOrder> order{{"A", 0, 0}, {"B", 1, 0}, {"C", 2, 0}};
  std::vector<PartRecord> log;
  int truly_inserted = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const PartOrder& part = order[i];
    const auto started = Clock::now();
    Station station(sim::canonicalTask(part.task), part.grasp, /*seed=*/i + 1);

    bt::Factory factory;
    nodes::registerInsertionNodes(factory, station.context());
    registerCellNodes(factory, log);
    auto blackboard = bt::Blackboard::create();
    blackboard->set("part", part.name);
    bt::Tree tree = factory.createTreeFromFile(tree_path, blackboard);
    const std::size_t records_before = log.size();
    const bt::NodeStatus status = tree.tickWhileRunning(std::chrono::milliseconds(0));
    station.stop();
    if (log.size() != records_before + 1) {
      std::fprintf(stderr, "%s: the tree finished %s without reporting part %s\n",
                   tree_path.c_str(), std::string(bt::toString(status)).c_str(), part.name.c_str());
      return 1;
    }
    const PartRecord& record = log.back();

    const double error = station.trueInsertionError(
        blackboard->get<nodes::BeliefHandle>("belief").value_or(nullptr));
    // The kinematic world does not collide the part with the plate, so a descent always
    // completes; the truth tells whether the part would have passed the hole.
    const bool truly = record.inserted && error < kSuccessError;
    if (truly) ++truly_inserted;
    const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
    std::printf(
        "part %s (canonical task %d, grasp %d): %s after %d step%s, fit probability %.2f (%s) | "
        "evaluation: true insertion error %.1f mm, %s | %.1f s\n",
        record.part.c_str(), part.task, part.grasp, record.inserted ? "inserted" : "not inserted",
        record.steps, record.steps == 1 ? "" : "s", record.fit_probability, record.reason.c_str(),
        error * 1e3, truly ? "success" : "failure", seconds);
    std::fflush(stdout);
  }
  int reported = 0;
  for (const PartRecord& record : log)
    reported += record.inserted ? 1 : 0;
  std::printf(
      "%d of %zu parts inserted (evaluation: true insertion error below %.0f mm). The "
      "robot reported %d inserted.\n",
      truly_inserted, order.size(), kSuccessError * 1e3, reported);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2) {
    std::fprintf(stderr, "usage: %s [TREE.xml]\n", argv[0]);
    return 64;
  }
  const std::string tree_path =
      argc == 2 ? argv[1] : TACTEX_EXAMPLES_DIR "/trees/assembly_cell.xml";
  try {
    return runCell(tree_path);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "assembly cell: %s\n", error.what());
    return 2;
  }
}
