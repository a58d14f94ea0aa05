// `tactex sim`: the simulated world from the command line. `objects` writes the evaluation set
// (meshes, holes, pictures); `roll` records what the gripper senses while rolling one object.
// This is evaluation tooling: it holds the simulator's ground truth and says so in its output.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cli_args.hpp"
#include "tactex/executive/json.hpp"
#include "tactex/figures/task_picture.hpp"
#include "tactex/geometry/mesh_file.hpp"
#include "tactex/robot/frame_log.hpp"
#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/kinematic_world.hpp"
#include "tactex/sim/object_generator.hpp"
#include "tactex/sim/simbody_world.hpp"
#include "tool_commands.hpp"

namespace tactex::cli {

const char* const kSimHelp =
    "usage: tactex sim objects --out DIR [--count N] [--seed S]\n"
    "       tactex sim roll --object N --seconds T --out DIR [options]\n"
    "\n"
    "objects  writes the canonical insertion tasks (or N tasks drawn from seed S onward):\n"
    "         object_NN.stl (object frame, metres, origin at the volume centroid),\n"
    "         hole_NN.txt (tactex-hole format), object_NN.png (the object seen along the\n"
    "         insertion axis in its target orientation with the hole outline, in mm) and\n"
    "         tasks.json (seeds, target orientations, acceptance numbers).\n"
    "roll     rolls canonical object N (0..14) in the simulated gripper with both rollers at\n"
    "         the same rate and records every reading to DIR/frames.bin (the frame-log format,\n"
    "         see robot/include/tactex/robot/frame_log.hpp); DIR/contacts_truth.ply holds the\n"
    "         touched points in the object frame, placed with the simulator's true pose\n"
    "         (ground truth, for evaluation).\n"
    "  --world kinematic|simbody   which simulator (default kinematic)\n"
    "  --roll-rate RAD_PER_S       roller rate (default 3.14)\n"
    "  --slip FRACTION             share of roll not transmitted (kinematic; default 0)\n"
    "  --depth-noise METRES        tactile depth noise sigma (default 0)\n"
    "  --seed S                    seed of the initial grasp and the noise (default 1)\n"
    "  --mismatch none|realistic   the kinematic world's departure from the estimator's model\n"
    "                              (default none; realistic: mean slip 0.1 varying +-30% with\n"
    "                              the contact, rolling ratio +3%, 0.5 degree revolute encoder\n"
    "                              noise, 0.5 mm axial wobble, 2% of maps without contact)\n"
    "  --slip-variation, --slip-rolling-ratio-error, --revolute-encoder-noise-sigma,\n"
    "  --axial-wobble, --contact-dropout VALUE\n"
    "                              one mismatch field (WorldConfig's parameter list), after\n"
    "                              --mismatch and --slip\n";

namespace {

std::string requireValue(const ParsedArgs& parsed, const std::string& flag) {
  const auto text = parsed.value(flag);
  if (!text) throw UsageError(flag + " is required");
  return *text;
}

std::string twoDigits(int index) {
  std::ostringstream name;
  name << std::setw(2) << std::setfill('0') << index;
  return name.str();
}

// The object's silhouette seen along the insertion axis in the target orientation, and the
// hole's outline over it: what a person checks to see that the hole was made for this object.
void drawTask(const sim::InsertionTask& task, int index, const std::string& path) {
  figures::TaskPictureFigure figure;
  figure.title = "Task " + twoDigits(index) + " (seed " + std::to_string(task.seed) +
                 "): object along the insertion axis, and its hole";
  figure.vertices_m = task.target.toRotationMatrix() * task.mesh.vertices;
  figure.faces = task.mesh.faces;
  figure.hole_outline_m.resize(2, task.hole.size());
  for (int k = 0; k < task.hole.size(); ++k) {
    const double theta = task.hole.theta()[static_cast<std::size_t>(k)];
    const double r = task.hole.radius()[static_cast<std::size_t>(k)];
    figure.hole_outline_m.col(k) = r * Eigen::Vector2d(std::cos(theta), std::sin(theta));
  }
  figures::writeTaskPicture(figure, path);
}

void writeTaskEntry(std::ostream& out, int index, const sim::InsertionTask& task) {
  const Eigen::Quaterniond& q = task.target;
  out << "  {\"index\": " << index << ", \"seed\": " << task.seed
      << ", \"attempt\": " << task.attempt << ", \"faces\": " << task.mesh.faceCount()
      << ", \"widest_extent_m\": " << sim::widestExtent(task.mesh) << ", \"target_wxyz\": ["
      << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z()
      << "], \"target_score_m\": " << task.fit.target_score
      << ", \"closest_far_error_m\": " << task.fit.closest_far_error << "}";
}

int runObjects(const ParsedArgs& parsed) {
  const std::filesystem::path out = requireValue(parsed, "--out");
  std::filesystem::create_directories(out);
  std::vector<sim::InsertionTask> tasks;
  if (parsed.value("--seed")) {
    const std::uint64_t first = parsed.count("--seed", 0);
    const auto count = static_cast<int>(parsed.count("--count", 15));
    for (int i = 0; i < count; ++i)
      tasks.push_back(sim::generateTask(first + i));
  } else {
    const auto count = static_cast<int>(parsed.count("--count", 15));
    if (count > 15)
      throw UsageError("--count without --seed expects at most 15 (the canonical set)");
    for (int i = 0; i < count; ++i)
      tasks.push_back(sim::canonicalTask(i));
  }
  std::ofstream index(out / "tasks.json");
  index << std::setprecision(10) << "[\n";
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const int n = static_cast<int>(i);
    geometry::writeStl((out / ("object_" + twoDigits(n) + ".stl")).string(), tasks[i].mesh);
    robot::writeHoleFile((out / ("hole_" + twoDigits(n) + ".txt")).string(), tasks[i].hole);
    drawTask(tasks[i], n, (out / ("object_" + twoDigits(n) + ".png")).string());
    writeTaskEntry(index, n, tasks[i]);
    index << (i + 1 < tasks.size() ? ",\n" : "\n");
  }
  index << "]\n";
  if (!index) throw std::runtime_error((out / "tasks.json").string() + ": write failed");
  std::cout << "{\"command\": \"sim objects\", \"tasks\": " << tasks.size()
            << ", \"out\": " << bt::jsonQuote(out.string()) << "}\n";
  return 0;
}

// Both simulators behind one pair of references, so the recording loop does not care which.
struct RollWorld {
  std::unique_ptr<sim::KinematicWorld> kinematic;
  std::unique_ptr<sim::SimbodyWorld> simbody;
  robot::RollerGrasper& grasper() { return kinematic ? kinematic->grasper() : simbody->grasper(); }
  const sim::Oracle& oracle() const { return kinematic ? kinematic->oracle() : simbody->oracle(); }
};

RollWorld makeWorld(const std::string& kind, const sim::WorldConfig& config,
                    const sim::InsertionTask& task, const Eigen::Quaterniond& in_hand) {
  RollWorld world;
  if (kind == "kinematic") {
    world.kinematic = std::make_unique<sim::KinematicWorld>(config, task.mesh, in_hand);
  } else if (kind == "simbody") {
    sim::WorldConfig with_hole = config;
    with_hole.cell.plate->hole = task.hole;
    world.simbody = std::make_unique<sim::SimbodyWorld>(with_hole, task.mesh, in_hand);
  } else {
    throw UsageError("--world expects 'kinematic' or 'simbody', got '" + kind + "'");
  }
  return world;
}

// The world's settings from the flags: the mismatch preset, then --slip, then single mismatch
// fields by their parameter-list names (so a bad value gets the list's message).
sim::WorldConfig worldConfigFrom(const ParsedArgs& parsed) {
  sim::WorldConfig config;
  if (const auto preset = parsed.value("--mismatch")) {
    try {
      config = config.withMismatch(*preset);
    } catch (const robot::InvalidParameter& refusal) {
      throw UsageError(std::string("--mismatch: ") + refusal.what());
    }
  }
  if (parsed.value("--slip")) config.slip.fraction = parsed.real("--slip", 0.0);
  config.depth_noise_sigma = parsed.real("--depth-noise", 0.0);
  config.seed = parsed.count("--seed", 1);
  auto set = [&](const std::string& flag, const auto& list, const std::string& name,
                 auto& options) {
    const auto text = parsed.value(flag);
    if (!text) return;
    try {
      list.set(options, name, *text);
    } catch (const robot::InvalidParameter& refusal) {
      throw UsageError(flag + ": " + refusal.what());
    }
  };
  set("--slip-variation", sim::SlipModel::parameters(), "variation", config.slip);
  set("--slip-rolling-ratio-error", sim::SlipModel::parameters(), "rolling_ratio_error",
      config.slip);
  for (const char* name : {"revolute_encoder_noise_sigma", "axial_wobble", "contact_dropout"}) {
    std::string flag = std::string("--") + name;
    std::replace(flag.begin(), flag.end(), '_', '-');
    set(flag, sim::WorldConfig::parameters(), name, config);
  }
  try {
    config.validate();
  } catch (const robot::InvalidParameter& refusal) {
    throw UsageError(refusal.what());
  }
  return config;
}

// Touched points in the object frame, placed with the true pose (ground truth).
void collectContacts(const robot::SensorFrame& frame, const robot::GripperModel& model,
                     const Eigen::Isometry3d& object_from_hand, std::vector<Eigen::Vector3d>& out) {
  for (robot::Side side : robot::kBothSides) {
    const robot::TactileMap& map = frame.tactile[static_cast<std::size_t>(robot::index(side))];
    const Eigen::Isometry3d object_from_roller =
        object_from_hand * model.rollerFrame(side, frame.joints);
    for (int row = 0; row < map.depth.rows(); ++row) {
      for (int col = 0; col < map.depth.cols(); ++col) {
        if (map.valid(row, col) == 0) continue;
        out.push_back(object_from_roller * model.pixelPoint(row, col, map.depth(row, col)));
      }
    }
  }
}

int runRoll(const ParsedArgs& parsed) {
  const std::filesystem::path out = requireValue(parsed, "--out");
  const auto object = static_cast<int>(parsed.count("--object", 0));
  if (!parsed.value("--object")) throw UsageError("--object is required");
  if (object > 14) throw UsageError("--object expects 0..14, got " + std::to_string(object));
  const double seconds = parsed.real("--seconds", -1.0);
  if (!(seconds > 0.0)) throw UsageError("--seconds expects a positive number of seconds");
  const double rate = parsed.real("--roll-rate", 3.14);
  const sim::WorldConfig config = worldConfigFrom(parsed);
  std::filesystem::create_directories(out);

  const sim::InsertionTask task = sim::canonicalTask(object);
  std::mt19937_64 rng(config.seed);
  const Eigen::Quaterniond in_hand = sim::uniformRotation(rng);
  RollWorld world = makeWorld(parsed.value("--world").value_or("kinematic"), config, task, in_hand);
  robot::RollerGrasper& grasper = world.grasper();
  robot::FrameLogWriter log((out / "frames.bin").string(), grasper.model());
  robot::JointRates rates;
  rates.roll = {rate, rate};
  grasper.commandJointRates(rates);
  std::vector<Eigen::Vector3d> contacts;
  const int steps = std::max(1, static_cast<int>(std::lround(seconds / config.frame_period)));
  for (int i = 0; i < steps; ++i) {
    const robot::SensorFrame& frame = grasper.step(config.frame_period);
    log.append(frame);
    collectContacts(frame, grasper.model(), world.oracle().objectInHand().inverse(), contacts);
  }
  Eigen::Matrix3Xd points(3, static_cast<Eigen::Index>(contacts.size()));
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    points.col(static_cast<Eigen::Index>(i)) = contacts[i];
  }
  geometry::writePly((out / "contacts_truth.ply").string(), points);
  std::cout << "{\"command\": \"sim roll\", \"object\": " << object
            << ", \"frames\": " << log.framesWritten()
            << ", \"contact_points\": " << contacts.size()
            << ", \"out\": " << bt::jsonQuote(out.string()) << "}\n";
  return 0;
}

}  // namespace

int runSim(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError("expected a sub-command: objects or roll");
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  const ParsedArgs parsed = parseArgs(
      rest,
      {"--out", "--count", "--seed", "--object", "--seconds", "--world", "--roll-rate", "--slip",
       "--depth-noise", "--mismatch", "--slip-variation", "--slip-rolling-ratio-error",
       "--revolute-encoder-noise-sigma", "--axial-wobble", "--contact-dropout"},
      {});
  if (!parsed.positional.empty()) throw UsageError("unexpected argument " + parsed.positional[0]);
  if (args[0] == "objects") return runObjects(parsed);
  if (args[0] == "roll") return runRoll(parsed);
  throw UsageError("unknown sub-command '" + args[0] + "', expected objects or roll");
}

}  // namespace tactex::cli
