// EVALUATION code: runs an insertion tree over a simulated grasper and judges the result
// with the simulator's ground truth after the tree has finished.
//
// What the tree sees is the robot side only: the nodes of tactex::nodes over an
// ObservedGrasper, an ObjectSensing, the work cell with the hole, and the scorer. The mode
// decides what is behind them:
//   dynamic    Simbody contact dynamics, tactile reconstruction (TactileObjectSensing)
//   kinematic  the CVODE kinematic world, tactile reconstruction
//   ideal      the kinematic world, idealized sensing (sim::IdealObjectSensing): the paper's
//              protocol, true surface points of each section and the true pose in the hand
// The tree file and the nodes are the same in all three.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tactex/estimation/belief/shape_belief.hpp"
#include "tactex/estimation/scoring/fit_scorer_model.hpp"
#include "tactex/evaluation/grasp_grid.hpp"  // initialGraspInHand, for the grasp index below
#include "tactex/evaluation/mission_truth.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/executive/tree.hpp"
#include "tactex/nodes/mission_context.hpp"
#include "tactex/robot/insertion_tolerance.hpp"
#include "tactex/sim/canonical_objects.hpp"

namespace tactex::evaluation {

enum class SensingMode { kDynamic, kKinematic, kIdeal };

[[nodiscard]] const char* toString(SensingMode mode);  // "dynamic", "kinematic", "ideal"
// Throws std::invalid_argument naming the text and the accepted names.
[[nodiscard]] SensingMode parseSensingMode(const std::string& text);

struct MissionSpec {
  std::string tree_path;    // the XML tree to run
  sim::InsertionTask task;  // the object (true mesh) and its hole
  int grasp = 0;            // initial grasp, 0..71 (estimation::initialSections order)
  std::uint64_t seed = 1;   // the world's and the nodes' generators derive from it
  SensingMode mode = SensingMode::kDynamic;
  double depth_noise = 0.0;     // m, tactile pixel noise (tactile modes)
  double encoder_noise = 1e-4;  // rad or m, per joint reading
  double cloud_noise = 0.0;     // m, noise on the ideal mode's surface points
  double slip = 0.0;            // share of the roll not transmitted (kinematic and ideal)
  double success_error = robot::kInsertionTolerance;  // m: a true error below this is a success
  // Scorer model for task.hole; built here when null (campaigns share one per hole).
  std::shared_ptr<const estimation::FitScorerModel> scorer;
  std::vector<std::shared_ptr<nodes::MissionListener>> listeners;
  // Called with the built tree before the first tick (loggers, progress observers); what it
  // returns is kept alive while the tree runs and released before the tree is destroyed.
  std::function<std::shared_ptr<void>(bt::Tree&)> attach_to_tree;
  // EVALUATION: called once the world is built, before the tree is loaded, with the factory
  // the tree is built from (the insertion nodes already registered), the mission's truth and
  // its event log. Campaigns register the paper protocol's oracle stop here and add listeners
  // that record the truth per step; both references live until the mission returns.
  std::function<void(bt::Factory&, const MissionTruth&, nodes::MissionLog&)> prepare;
  // Wall seconds the tree may run; past them it is halted and the outcome says timed_out
  // (checked between ticks). 0: no limit.
  double max_wall_seconds = 0.0;

  // Throws std::invalid_argument naming the field: a missing tree file, a grasp out of range,
  // a negative or non-finite noise, a slip outside [0, 1), a bad success error, a negative
  // time limit.
  void validate() const;
};

// Wall seconds per stage, from the tree's transitions.
using StageSeconds = std::map<std::string, double>;

struct MissionOutcome {
  std::string mode;
  bt::NodeStatus tree_status = bt::NodeStatus::kIdle;
  int steps = 0;  // exploration steps the tree made
  // The robot's own view at the end.
  double best_fit_probability = 0.0;
  int best_orientation = -1;
  // The last failure the tree reported (it may have recovered from it).
  std::string failed_node;
  std::string failure_reason;
  std::string failure_stage;  // grasp, exploration, belief, scoring, reorientation, insertion
  // EVALUATION, from the ground truth after the tree finished, with the belief's centre on the
  // hole axis as the nodes place it (the true centroid may be off it by the estimate's error):
  double chosen_error = -1.0;    // m, true error of the best orientation, -1 if none
  double achieved_error = -1.0;  // m, true error of the orientation the object is in now
  bool success = false;          // the tree succeeded and achieved_error < success_error
  bool timed_out = false;        // halted at MissionSpec::max_wall_seconds
  double wall_seconds = 0.0;
  double simulated_seconds = 0.0;
  StageSeconds stage_seconds;
  // For reports and figures.
  std::shared_ptr<const estimation::ShapeBelief> belief;  // the last fitted, or null
  Eigen::Matrix3Xd cloud;                                 // sensing's points, its object frame
  Eigen::Isometry3d estimated_from_true = Eigen::Isometry3d::Identity();  // frames at the end
  std::string summary() const;                                            // one line
};

// Builds the world, the sensing and the context, loads the tree, ticks it to the end, then
// reads the truth. Bad input (see MissionSpec::validate, a tree that does not load, a port out
// of range) throws before anything moves; whatever the tree does is an outcome.
[[nodiscard]] MissionOutcome runSimulatedMission(const MissionSpec& spec);

// The stage a node ID belongs to ("other" for nodes outside the mission).
[[nodiscard]] std::string stageOf(const std::string& registration_id);

}  // namespace tactex::evaluation
