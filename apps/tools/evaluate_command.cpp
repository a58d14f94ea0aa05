// `tactex evaluate reconstruction`: the tactile reconstruction against the simulator's truth,
// over canonical objects and initial grasps. Evaluation tooling: it holds the truth, and reads
// it only after each reconstruction is done (evaluation/reconstruction_evaluation.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_args.hpp"
#include "number_text.hpp"
#include "parameter_flags.hpp"
#include "tactex/evaluation/grasp_grid.hpp"
#include "tactex/evaluation/reconstruction_evaluation.hpp"
#include "tactex/executive/json.hpp"
#include "tactex/figures/reconstruction_plot.hpp"
#include "tactex/sim/canonical_objects.hpp"
#include "tool_commands.hpp"
#include "world_flags.hpp"

namespace tactex::cli {
namespace {

constexpr double kDegree = M_PI / 180.0;
constexpr int kCanonicalObjects = 15;

// The option groups a user sets by parameter name, with their flag prefixes.
const char* const kKinematicPrefix = "kinematic";
const char* const kSimbodyPrefix = "simbody";
const char* const kReconstructorPrefix = "reconstructor";

std::string buildHelp() {
  std::string text =
      "usage: tactex evaluate reconstruction --out DIR [options]\n"
      "\n"
      "Measures the tactile reconstruction against the simulator's truth, per pair of canonical\n"
      "object and initial grasp: rolls one section in the simulated world (as `tactex sim\n"
      "roll`), reconstructs it from the frames alone (as `tactex reconstruct --frames`), and\n"
      "only then compares with the truth: the cloud after the best rigid alignment onto the\n"
      "true contacts, per point the distance to the nearest true contact (median, 90th\n"
      "percentile, share beyond 3 mm), the orientation drift of the estimated pose against\n"
      "the true pose from the first keyframe to the last, and every loop closure the pose\n"
      "graph took checked against the true poses (a full turn is false when the object truly\n"
      "turned more than 0.12 rad more or less than one turn between its keyframes, or when\n"
      "the rotation it measured is more than 0.12 rad from the true one, a twist about the\n"
      "grasp axis apart (closures.csv lists it); a revisit when its\n"
      "measurement puts the later patch's true contacts, by their median, more than 1.5 mm\n"
      "off the true surface). A pair holds when its median is <= 1.5 mm and <= 10% of its\n"
      "points lie beyond 3 mm. Progress goes to stderr, one line per pair.\n"
      "  --objects LIST   canonical objects, e.g. 0-14 (default), 3, 0,2,5-7\n"
      "  --grasps K       K of the paper's 72 initial grasps (12 azimuths x 6 polar angles of\n"
      "                   the first section's axis), spread evenly, the same K for every\n"
      "                   object (default 12; 36 are the distinct sections)\n"
      "  --world W        kinematic (default) or simbody\n"
      "  --seconds T      simulated roll per pair (default 4)\n"
      "  --roll-rate R    both rollers' rate, rad/s (default 3.14)\n"
      "  --grip-squeeze M finger setpoints re-aimed M metres inside their readings every\n"
      "                   frame, as a robot holds what it rolls (default 0.005; 0 leaves\n"
      "                   them where the grasp put them)\n"
      "  --seed S         seed of the worlds' noise: the pair (object o, grasp g) seeds its\n"
      "                   world with std::seed_seq{S, o, g} (default 1)\n"
      "  --figures N      draw the N worst pairs (largest median; default 3)\n"
      "  --mismatch none|realistic\n"
      "                   the kinematic world's departure from the estimator's model\n"
      "                   (sim::WorldConfig::withMismatch; default none), before the single\n"
      "                   settings below\n"
      "  --out DIR        results.csv (one row per pair, with the object's true turn and the\n"
      "                   share of the true contacts its cloud covers within 3 mm),\n"
      "                   closures.csv (every closure checked), keyframes.csv (every\n"
      "                   keyframe's pose against the truth: rotation error and how far\n"
      "                   it misplaces its own true contacts), summary.json, and\n"
      "                   worst_NN_object_OO_grasp_GG.png (the reconstructed cloud, aligned,\n"
      "                   over the true mesh)\n"
      "\n"
      "World settings, by their parameter names (WorldConfig):\n";
  text += flagHelp(sim::WorldConfig::parameters());
  text += "Slip (WorldConfig.slip):\n";
  text += flagHelp(sim::SlipModel::parameters(), kSlipFlagPrefix);
  text += "Kinematic world (KinematicOptions; --world kinematic):\n";
  text += flagHelp(sim::KinematicOptions::parameters(), kKinematicPrefix);
  text += "Simbody world (SimbodyWorldOptions; --world simbody):\n";
  text += flagHelp(sim::SimbodyWorldOptions::parameters(), kSimbodyPrefix);
  text +=
      "Reconstruction: --reconstructor-NAME VALUE sets ReconstructorOptions' parameter NAME\n"
      "(dashes for underscores, e.g. --reconstructor-keyframe-angle 0.03); by default the\n"
      "options `tactex reconstruct` uses.\n\n";
  text += evaluateBeliefHelp();
  return text;
}

const std::string& helpText() {
  static const std::string text = buildHelp();
  return text;
}

// "0-14", "3", "0,2,5-7": the canonical objects in the order given, each once.
std::vector<int> parseObjects(const std::string& text) {
  const std::string expected = "expected canonical objects 0..14 as a list such as 0-14 or 0,3,5-7";
  std::vector<int> objects;
  std::stringstream list(text);
  std::string item;
  const auto number = [&](const std::string& part) {
    if (part.empty() || part.find_first_not_of("0123456789") != std::string::npos ||
        part.size() > 3) {
      throw UsageError("--objects '" + text + "': '" + part + "' is not a number; " + expected);
    }
    const int value = std::stoi(part);
    if (value >= kCanonicalObjects) {
      throw UsageError("--objects '" + text + "': object " + part + " out of range; " + expected);
    }
    return value;
  };
  while (std::getline(list, item, ',')) {
    const std::size_t dash = item.find('-');
    const int first = number(item.substr(0, dash));
    const int last = dash == std::string::npos ? first : number(item.substr(dash + 1));
    if (last < first) {
      throw UsageError("--objects '" + text + "': range " + item + " runs backwards; " + expected);
    }
    for (int o = first; o <= last; ++o) {
      if (std::find(objects.begin(), objects.end(), o) == objects.end()) objects.push_back(o);
    }
  }
  if (objects.empty() || text.back() == ',')
    throw UsageError("--objects '" + text + "': " + expected);
  return objects;
}

std::uint64_t pairSeed(std::uint64_t seed, int object, int grasp) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(object), static_cast<std::uint32_t>(grasp)};
  std::uint32_t words[2];
  sequence.generate(words, words + 2);
  return (static_cast<std::uint64_t>(words[0]) << 32) | words[1];
}

struct PairResult {
  int object = 0;
  geometry::TriangleMesh mesh;  // the true object, for the figures
  evaluation::ReconstructionEvaluation evaluation;
  double seconds = 0.0;
};

// A number for the CSV and the progress line: fixed decimals, "nan" when missing.
std::string fixed(double value, int decimals) {
  return fixedText(value, decimals, "nan");
}

nlohmann::json jsonNumber(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

std::string progressLine(std::size_t done, std::size_t total, const PairResult& pair,
                         const std::string& world) {
  const evaluation::ReconstructionEvaluation& e = pair.evaluation;
  std::ostringstream line;
  line << "[" << done << "/" << total << "] object " << pair.object << " grasp " << e.grasp
       << " (polar " << fixed(e.grasp_polar / kDegree, 0) << ", azimuth "
       << fixed(e.grasp_azimuth / kDegree, 0) << " deg, " << world << "): " << e.cloud.points
       << " points, median " << fixed(e.cloud.median * 1e3, 2) << " mm, p90 "
       << fixed(e.cloud.p90 * 1e3, 2) << " mm, beyond 3 mm " << fixed(e.cloud.beyond_share, 3)
       << ", drift " << fixed(e.drift / kDegree, 2) << " deg, turned "
       << fixed(e.true_turn / kDegree, 0) << " deg, coverage " << fixed(e.cloud.coverage, 2)
       << ", closures " << e.closures_in_graph << " (" << e.false_closures << " false), "
       << (e.holds ? "holds" : "FAILS") << ", " << fixed(pair.seconds, 1) << " s (roll "
       << fixed(e.roll_seconds, 1) << ", reconstruction " << fixed(e.reconstruction_seconds, 1)
       << ", truth " << fixed(e.comparison_seconds, 1) << ")";
  if (!e.error.empty()) line << ": " << e.error;
  return line.str();
}

void writeResults(const std::filesystem::path& file, const std::vector<PairResult>& pairs,
                  const std::string& world) {
  std::ofstream out(file);
  out << "object,grasp,grasp_polar_deg,grasp_azimuth_deg,world,points,median_mm,p90_mm,"
         "beyond_3mm_share,drift_deg,closures,false_closures,holds,seconds,true_turn_deg,"
         "coverage,error\n";
  for (const PairResult& pair : pairs) {
    const evaluation::ReconstructionEvaluation& e = pair.evaluation;
    out << pair.object << "," << e.grasp << "," << fixed(e.grasp_polar / kDegree, 1) << ","
        << fixed(e.grasp_azimuth / kDegree, 1) << "," << world << "," << e.cloud.points << ","
        << fixed(e.cloud.median * 1e3, 3) << "," << fixed(e.cloud.p90 * 1e3, 3) << ","
        << fixed(e.cloud.beyond_share, 4) << "," << fixed(e.drift / kDegree, 3) << ","
        << e.closures_in_graph << "," << e.false_closures << "," << (e.holds ? 1 : 0) << ","
        << fixed(pair.seconds, 2) << "," << fixed(e.true_turn / kDegree, 1) << ","
        << fixed(e.cloud.coverage, 3) << "," << bt::jsonQuote(e.error) << "\n";
  }
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

void writeClosures(const std::filesystem::path& file, const std::vector<PairResult>& pairs) {
  std::ofstream out(file);
  out << "object,grasp,earlier,later,full_turn,in_graph,registered,true_turn_deg,"
         "full_turn_error_deg,grasp_axis_twist_deg,pose_change_deg,revisit_distance_mm,false\n";
  for (const PairResult& pair : pairs) {
    for (const evaluation::ClosureCheck& c : pair.evaluation.closures) {
      out << pair.object << "," << pair.evaluation.grasp << "," << c.earlier << "," << c.later
          << "," << (c.full_turn ? 1 : 0) << "," << (c.in_graph ? 1 : 0) << ","
          << (c.registered ? 1 : 0) << "," << fixed(c.true_turn / kDegree, 2) << ","
          << fixed(c.full_turn_error / kDegree, 2) << "," << fixed(c.grasp_axis_twist / kDegree, 2)
          << "," << fixed(c.pose_change / kDegree, 2) << "," << fixed(c.revisit_distance * 1e3, 3)
          << "," << (c.is_false ? 1 : 0) << "\n";
    }
  }
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

void writeKeyframes(const std::filesystem::path& file, const std::vector<PairResult>& pairs) {
  std::ofstream out(file);
  out << "object,grasp,keyframe,time_s,true_turn_deg,rotation_error_deg,placement_error_mm,"
         "centre_error_x_mm,centre_error_y_mm,centre_error_z_mm\n";
  for (const PairResult& pair : pairs) {
    for (const evaluation::KeyframeCheck& k : pair.evaluation.keyframe_checks) {
      out << pair.object << "," << pair.evaluation.grasp << "," << k.keyframe << ","
          << fixed(k.time, 3) << "," << fixed(k.true_turn / kDegree, 2) << ","
          << fixed(k.rotation_error / kDegree, 2) << "," << fixed(k.placement_error * 1e3, 3);
      for (int axis = 0; axis < 3; ++axis)
        out << "," << fixed(k.centre_error[axis] * 1e3, 3);
      out << "\n";
    }
  }
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

// Pairs by decreasing median, those without a cloud first (they are the worst).
std::vector<std::size_t> worstFirst(const std::vector<PairResult>& pairs) {
  std::vector<std::size_t> order(pairs.size());
  std::iota(order.begin(), order.end(), 0);
  const auto badness = [&](std::size_t i) {
    const double median = pairs[i].evaluation.cloud.median;
    return std::isfinite(median) ? median : std::numeric_limits<double>::infinity();
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return badness(a) > badness(b); });
  return order;
}

std::string twoDigits(int value) {
  std::ostringstream text;
  text << std::setw(2) << std::setfill('0') << value;
  return text.str();
}

// The worst pairs' clouds over their true meshes; returns the files written.
std::vector<std::string> drawWorst(const std::filesystem::path& out,
                                   const std::vector<PairResult>& pairs,
                                   const std::vector<std::size_t>& order, int count,
                                   const std::string& world) {
  std::vector<std::string> files;
  for (std::size_t rank = 0; rank < order.size() && static_cast<int>(files.size()) < count;
       ++rank) {
    const PairResult& pair = pairs[order[rank]];
    const evaluation::ReconstructionEvaluation& e = pair.evaluation;
    if (e.cloud_in_truth.cols() == 0) continue;  // nothing to draw
    figures::ReconstructionFigure figure;
    std::ostringstream title;
    title << "Object " << pair.object << ", grasp " << e.grasp << " (" << world << "): median "
          << fixed(e.cloud.median * 1e3, 1) << " mm, " << fixed(100.0 * e.cloud.beyond_share, 0)
          << "% beyond 3 mm, drift " << fixed(e.drift / kDegree, 1) << " deg";
    figure.title = title.str();
    figure.reconstructed_m = e.cloud_in_truth;
    figure.truth_vertices_m = pair.mesh.vertices;
    figure.truth_faces = pair.mesh.faces;
    const std::string name = "worst_" + twoDigits(static_cast<int>(files.size()) + 1) + "_object_" +
                             twoDigits(pair.object) + "_grasp_" + twoDigits(e.grasp) + ".png";
    figures::writeReconstructionFigure(figure, (out / name).string());
    files.push_back(name);
  }
  return files;
}

nlohmann::json parameterValues(const ParsedArgs& parsed, const std::set<std::string>& generic) {
  nlohmann::json set = nlohmann::json::object();
  for (const std::string& flag : generic) {
    if (const auto text = parsed.value(flag)) set[flag] = *text;
  }
  return set;
}

int runReconstructionEvaluation(const std::vector<std::string>& args) {
  std::set<std::string> generic;
  addFlags(sim::WorldConfig::parameters(), generic);
  addFlags(sim::SlipModel::parameters(), generic, kSlipFlagPrefix);
  addFlags(sim::KinematicOptions::parameters(), generic, kKinematicPrefix);
  addFlags(sim::SimbodyWorldOptions::parameters(), generic, kSimbodyPrefix);
  addFlags(estimation::ReconstructorOptions::parameters(), generic, kReconstructorPrefix);
  std::set<std::string> flags{"--objects",   "--grasps",       "--world", "--seconds",
                              "--roll-rate", "--grip-squeeze", "--seed",  "--figures",
                              "--mismatch",  "--out"};
  flags.insert(generic.begin(), generic.end());
  const ParsedArgs parsed = parseArgs(args, flags, {});
  if (!parsed.positional.empty()) throw UsageError("unexpected argument " + parsed.positional[0]);
  const auto out_text = parsed.value("--out");
  if (!out_text) throw UsageError("--out is required");
  const std::filesystem::path out(*out_text);

  const std::vector<int> objects = parseObjects(parsed.value("--objects").value_or("0-14"));
  const std::uint64_t grasp_count = parsed.count("--grasps", 12);
  if (grasp_count < 1 || grasp_count > static_cast<std::uint64_t>(evaluation::graspGridSize())) {
    throw UsageError("--grasps " + std::to_string(grasp_count) + ": expected 1.." +
                     std::to_string(evaluation::graspGridSize()) +
                     " (initial grasps of the 12 x 6 grid)");
  }
  const std::vector<int> grasps = evaluation::evenGraspSubset(static_cast<int>(grasp_count));
  evaluation::ReconstructionSettings settings;
  const std::string world_text = parsed.value("--world").value_or("kinematic");
  try {
    settings.world.kind = evaluation::parseRollWorld(world_text);
  } catch (const std::invalid_argument& refusal) {
    throw UsageError(std::string("--world: ") + refusal.what());
  }
  const std::string world = evaluation::toString(settings.world.kind);
  settings.seconds = parsed.real("--seconds", 4.0);
  if (!(settings.seconds > 0.0)) {
    throw UsageError("--seconds " + *parsed.value("--seconds") +
                     ": expected a positive number of simulated seconds");
  }
  settings.roll_rate = parsed.real("--roll-rate", 3.14);
  if (!(settings.roll_rate > 0.0)) {
    throw UsageError("--roll-rate " + *parsed.value("--roll-rate") +
                     ": expected a positive rate (rad/s)");
  }
  settings.grip_squeeze = parsed.real("--grip-squeeze", 0.005);
  if (!(settings.grip_squeeze >= 0.0)) {
    throw UsageError("--grip-squeeze " + *parsed.value("--grip-squeeze") +
                     ": expected a distance >= 0 (m)");
  }
  const std::uint64_t seed = parsed.count("--seed", 1);
  const auto figure_count = static_cast<int>(parsed.count("--figures", 3));
  // The mismatch preset first, so that single fields given by name refine it.
  applyMismatchPreset(parsed, settings.world.config);
  applyWorldFieldFlags(parsed, settings.world.config);
  setFromFlags(parsed, sim::KinematicOptions::parameters(), settings.world.kinematic,
               kKinematicPrefix);
  setFromFlags(parsed, sim::SimbodyWorldOptions::parameters(), settings.world.simbody,
               kSimbodyPrefix);
  setFromFlags(parsed, estimation::ReconstructorOptions::parameters(), settings.reconstructor,
               kReconstructorPrefix);
  // Cross-field checks the lists alone do not make (e.g. the Simbody frictions) before
  // anything runs, naming the fields.
  try {
    settings.world.config.validate();
    settings.world.kinematic.validate();
    settings.world.simbody.validate();
    if (settings.world.kind == evaluation::RollWorld::kSimbody) {
      settings.world.config.requireNoKinematicMismatch("the Simbody world");
    }
  } catch (const std::invalid_argument& refusal) {
    throw UsageError(refusal.what());
  }
  std::filesystem::create_directories(out);

  std::vector<PairResult> pairs;
  const std::size_t total = objects.size() * grasps.size();
  for (int object : objects) {
    const sim::InsertionTask task = sim::canonicalTask(object);
    for (int grasp : grasps) {
      const auto started = std::chrono::steady_clock::now();
      evaluation::ReconstructionSettings pair_settings = settings;
      pair_settings.world.config.seed = pairSeed(seed, object, grasp);
      PairResult pair;
      pair.object = object;
      pair.mesh = task.mesh;
      try {
        pair.evaluation = evaluation::evaluateReconstruction(task, grasp, pair_settings);
      } catch (const std::exception& failure) {
        pair.evaluation.grasp = grasp;
        pair.evaluation.error = failure.what();
      }
      pair.seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      pairs.push_back(std::move(pair));
      std::cerr << progressLine(pairs.size(), total, pairs.back(), world) << std::endl;
    }
  }

  writeResults(out / "results.csv", pairs, world);
  writeClosures(out / "closures.csv", pairs);
  writeKeyframes(out / "keyframes.csv", pairs);
  const std::vector<std::size_t> order = worstFirst(pairs);
  const std::vector<std::string> figures = drawWorst(out, pairs, order, figure_count, world);

  int holding = 0;
  int turned_full = 0;  // the object truly turned one revolution or more
  int holding_turned_full = 0;
  int closures = 0;
  int false_closures = 0;
  int full_turns = 0;
  int false_full_turns = 0;
  for (const PairResult& pair : pairs) {
    holding += pair.evaluation.holds ? 1 : 0;
    const bool full = pair.evaluation.true_turn >= 2.0 * M_PI;
    turned_full += full ? 1 : 0;
    holding_turned_full += full && pair.evaluation.holds ? 1 : 0;
    closures += pair.evaluation.closures_in_graph;
    false_closures += pair.evaluation.false_closures;
    for (const evaluation::ClosureCheck& c : pair.evaluation.closures) {
      if (!c.full_turn || !c.in_graph) continue;
      ++full_turns;
      false_full_turns += c.is_false ? 1 : 0;
    }
  }
  nlohmann::json summary;
  summary["command"] = "evaluate reconstruction";
  summary["pairs"] = pairs.size();
  summary["holding"] = holding;
  summary["holding_share"] = pairs.empty() ? 0.0 : static_cast<double>(holding) / pairs.size();
  summary["turned_full_revolution"] = turned_full;
  summary["holding_and_turned_full_revolution"] = holding_turned_full;
  summary["closures"] = closures;
  summary["false_closures"] = false_closures;
  summary["full_turn_closures"] = full_turns;
  summary["false_full_turn_closures"] = false_full_turns;
  summary["errors"] = std::count_if(pairs.begin(), pairs.end(), [](const PairResult& pair) {
    return !pair.evaluation.error.empty();
  });
  nlohmann::json worst = nlohmann::json::array();
  for (std::size_t rank = 0; rank < order.size() && rank < 10; ++rank) {
    const PairResult& pair = pairs[order[rank]];
    worst.push_back({{"object", pair.object},
                     {"grasp", pair.evaluation.grasp},
                     {"median_mm", jsonNumber(pair.evaluation.cloud.median * 1e3)},
                     {"beyond_3mm_share", jsonNumber(pair.evaluation.cloud.beyond_share)},
                     {"drift_deg", jsonNumber(pair.evaluation.drift / kDegree)},
                     {"true_turn_deg", pair.evaluation.true_turn / kDegree},
                     {"coverage", jsonNumber(pair.evaluation.cloud.coverage)}});
  }
  summary["worst"] = worst;
  summary["figures"] = figures;
  const evaluation::TruthComparisonOptions& comparison = settings.comparison;
  summary["config"] = {{"objects", objects},
                       {"grasps", grasps},
                       {"world", world},
                       {"seconds", settings.seconds},
                       {"roll_rate", settings.roll_rate},
                       {"grip_squeeze", settings.grip_squeeze},
                       {"mismatch", parsed.value("--mismatch").value_or("none")},
                       {"seed", seed},
                       {"parameters", parameterValues(parsed, generic)},
                       {"hold",
                        {{"median_m", comparison.hold_median},
                         {"beyond_share", comparison.hold_beyond_share},
                         {"beyond_m", comparison.beyond_distance}}},
                       {"full_turn_tolerance_rad", comparison.full_turn_tolerance},
                       {"revisit_max_distance_m", comparison.revisit_max_distance}};
  summary["truth_note"] =
      "the distances, drifts and closure checks come from the simulator's truth, read after "
      "each reconstruction was done";
  std::ofstream(out / "summary.json") << summary.dump(2) << "\n";

  std::cout << "{\"command\": \"evaluate reconstruction\", \"pairs\": " << pairs.size()
            << ", \"holding\": " << holding << ", \"closures\": " << closures
            << ", \"false_closures\": " << false_closures
            << ", \"out\": " << bt::jsonQuote(out.string()) << "}\n";
  return 0;
}

}  // namespace

const char* const kEvaluateHelp = helpText().c_str();

int runEvaluate(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError("expected a sub-command: reconstruction or belief");
  if (args[0] == "belief") {
    return runBeliefEvaluation(std::vector<std::string>(args.begin() + 1, args.end()));
  }
  if (args[0] != "reconstruction") {
    throw UsageError("unknown sub-command '" + args[0] + "', expected reconstruction or belief");
  }
  return runReconstructionEvaluation(std::vector<std::string>(args.begin() + 1, args.end()));
}

}  // namespace tactex::cli
