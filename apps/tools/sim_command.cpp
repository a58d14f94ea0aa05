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
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_args.hpp"
#include "parameter_flags.hpp"
#include "tactex/evaluation/grasp_grid.hpp"
#include "tactex/evaluation/section_roll.hpp"
#include "tactex/executive/json.hpp"
#include "tactex/figures/task_picture.hpp"
#include "tactex/geometry/mesh_file.hpp"
#include "tactex/robot/frame_log.hpp"
#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/object_generator.hpp"
#include "tactex/sim/uniform_draws.hpp"
#include "tool_commands.hpp"
#include "world_flags.hpp"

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
    "  --grip-squeeze METRES       finger setpoints re-aimed this far inside their readings\n"
    "                              every frame (default 0.005; 0 leaves them where the grasp\n"
    "                              put them, and a lumpy object may slip out)\n"
    "  --slip FRACTION             share of roll not transmitted (kinematic; default 0)\n"
    "  --depth-noise METRES        tactile depth noise sigma (default 0)\n"
    "  --grasp K                   initial grasp K of the paper's grid (0..71, the grid\n"
    "                              `tactex run --grasp` and `tactex evaluate` use); without\n"
    "                              it the initial grasp is drawn uniformly from --seed\n"
    "  --seed S                    seed of the noise, and of the initial grasp without --grasp\n"
    "                              (default 1)\n"
    "  --mismatch none|realistic   the kinematic world's departure from the estimator's model\n"
    "                              (default none; realistic: mean slip 0.1 varying +-30% with\n"
    "                              the contact, rolling ratio +3%, 0.5 degree revolute encoder\n"
    "                              noise, 0.5 mm axial wobble, 2% of maps without contact)\n"
    "  --slip-variation, --slip-rolling-ratio-error, --revolute-encoder-noise-sigma,\n"
    "  --axial-wobble, --contact-dropout, ... VALUE\n"
    "                              any field of WorldConfig's and SlipModel's parameter lists\n"
    "                              (slip fields with the prefix --slip-), applied after\n"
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

// The world's settings from the flags: the mismatch preset, then --slip and --depth-noise, then
// any field by its parameter-list flag (so a bad value gets the list's message).
sim::WorldConfig worldConfigFrom(const ParsedArgs& parsed) {
  sim::WorldConfig config;
  applyMismatchPreset(parsed, config);
  if (parsed.value("--slip")) config.slip.fraction = parsed.real("--slip", 0.0);
  config.depth_noise_sigma = parsed.real("--depth-noise", 0.0);
  config.seed = parsed.count("--seed", 1);
  applyWorldFieldFlags(parsed, config);
  try {
    config.validate();
  } catch (const robot::InvalidParameter& refusal) {
    throw UsageError(refusal.what());
  }
  return config;
}

int runRoll(const ParsedArgs& parsed) {
  const std::filesystem::path out = requireValue(parsed, "--out");
  const auto object = static_cast<int>(parsed.count("--object", 0));
  if (!parsed.value("--object")) throw UsageError("--object is required");
  if (object > 14) throw UsageError("--object expects 0..14, got " + std::to_string(object));
  evaluation::SectionRollSpec spec;
  spec.seconds = parsed.real("--seconds", -1.0);
  if (!(spec.seconds > 0.0)) throw UsageError("--seconds expects a positive number of seconds");
  spec.roll_rate = parsed.real("--roll-rate", 3.14);
  spec.grip_squeeze = parsed.real("--grip-squeeze", 0.005);
  if (!(spec.grip_squeeze >= 0.0)) throw UsageError("--grip-squeeze expects a distance >= 0");
  try {
    spec.world.kind = evaluation::parseRollWorld(parsed.value("--world").value_or("kinematic"));
  } catch (const std::invalid_argument& refusal) {
    throw UsageError(std::string("--world: ") + refusal.what());
  }
  spec.world.config = worldConfigFrom(parsed);
  const sim::WorldConfig& config = spec.world.config;
  if (parsed.value("--grasp")) {
    const std::uint64_t grasp = parsed.count("--grasp", 0);
    if (grasp >= static_cast<std::uint64_t>(evaluation::graspGridSize())) {
      throw UsageError("--grasp expects 0.." + std::to_string(evaluation::graspGridSize() - 1) +
                       ", got " + std::to_string(grasp));
    }
    spec.object_in_hand = evaluation::initialGraspInHand(static_cast<int>(grasp));
  } else {
    std::mt19937_64 rng(config.seed);
    spec.object_in_hand = sim::uniformRotation(rng);
  }
  std::filesystem::create_directories(out);

  const sim::InsertionTask task = sim::canonicalTask(object);
  // Both worlds sense with the configured gripper; frames stream to disk as they come.
  robot::FrameLogWriter log((out / "frames.bin").string(), config.gripper);
  const evaluation::SectionRoll roll = evaluation::rollSection(
      task, spec, [&log](const robot::SensorFrame& frame) { log.append(frame); });
  geometry::writePly((out / "contacts_truth.ply").string(), roll.truth.contacts);
  std::cout << "{\"command\": \"sim roll\", \"object\": " << object
            << ", \"frames\": " << log.framesWritten()
            << ", \"contact_points\": " << roll.truth.contacts.cols()
            << ", \"out\": " << bt::jsonQuote(out.string()) << "}\n";
  return 0;
}

}  // namespace

int runSim(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError("expected a sub-command: objects or roll");
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  std::set<std::string> flags = {"--out",     "--count",       "--seed",      "--object",
                                 "--seconds", "--world",       "--roll-rate", "--grip-squeeze",
                                 "--slip",    "--depth-noise", "--grasp",     "--mismatch"};
  addFlags(sim::WorldConfig::parameters(), flags);
  addFlags(sim::SlipModel::parameters(), flags, kSlipFlagPrefix);
  const ParsedArgs parsed = parseArgs(rest, flags, {});
  if (!parsed.positional.empty()) throw UsageError("unexpected argument " + parsed.positional[0]);
  if (args[0] == "objects") return runObjects(parsed);
  if (args[0] == "roll") return runRoll(parsed);
  throw UsageError("unknown sub-command '" + args[0] + "', expected objects or roll");
}

}  // namespace tactex::cli
