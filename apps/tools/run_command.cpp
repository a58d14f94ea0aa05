// `tactex run`: one insertion mission, a behavior tree over the simulated roller grasper, from
// the first grasp to the insertion, with a live progress display and a report folder.
#include <sqlite3.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_args.hpp"
#include "orientation_score_map.hpp"
#include "shipped_trees.hpp"
#include "tactex/evaluation/mission_diagnosis.hpp"
#include "tactex/evaluation/paper_mode_mission.hpp"
#include "tactex/evaluation/simulated_mission.hpp"
#include "tactex/executive/sqlite_logger.hpp"
#include "tactex/figures/reconstruction_plot.hpp"
#include "tactex/geometry/mesh_file.hpp"
#include "tactex/robot/hole_contour.hpp"
#include "tactex/sim/canonical_objects.hpp"
#include "tool_commands.hpp"

namespace tactex::cli {

const char* const kRunHelp =
    "usage: tactex run [TREE.xml] [options]\n"
    "\n"
    "Runs one insertion mission: the behavior tree (default: the shipped BO tree,\n"
    "insert_unknown_object.xml) over the simulated Tactile-Enabled Roller Grasper, from the\n"
    "first grasp through exploration, reconstruction, scoring and reorientation to the\n"
    "insertion. The tree sees the robot side only; success and the insertion error come from\n"
    "the simulator's truth after the tree has finished. Without arguments: canonical object 0\n"
    "in the Simbody world.\n"
    "  --object N          canonical object 0..14 with its hole (default 0)\n"
    "  --mesh FILE --hole FILE\n"
    "                      an object mesh (STL/PLY/OBJ, metres) and a tactex-hole file instead\n"
    "  --grasp K           initial grasp 0..71 (default 0)\n"
    "  --seed S            seed of the world and the nodes (default 1)\n"
    "  --sim MODE          dynamic (Simbody, default), kinematic (CVODE world) or ideal (the\n"
    "                      paper's protocol: true surface points of each section)\n"
    "  --noise-depth M     tactile depth noise per pixel (m, default 0)\n"
    "  --noise-cloud M     noise on the ideal mode's points (m, default 0)\n"
    "  --slip F            share of the roll not transmitted (kinematic/ideal, default 0)\n"
    "  --out DIR           report folder (default: tactex_run): report.json, run.sqlite,\n"
    "                      cloud.ply, mean_mesh.ply, reconstruction.png, score_map.png (the\n"
    "                      last scoring step)\n";

namespace {

// A noise level (m) from the command line: refused here, naming the flag, when negative.
double parseNoise(const ParsedArgs& args, const std::string& flag) {
  const double value = args.real(flag, 0.0);
  if (!std::isfinite(value) || value < 0.0) {
    throw UsageError(flag + " '" + *args.value(flag) + "': expected a noise level >= 0 (m)");
  }
  return value;
}

std::string defaultTree() {
  return (shippedTreesDirectory() / "insert_unknown_object.xml").string();
}

// Progress: one updating line on a terminal, plain lines otherwise.
class RunProgress final : public nodes::MissionListener {
 public:
  explicit RunProgress(bool terminal) : terminal_(terminal), started_(Clock::now()) {}
  void note(const std::string& node, const std::string& text) override { show(node, text); }
  void failed(const std::string& node, const std::string& reason) override {
    show(node, "FAILED: " + reason, true);
  }
  void scored(int step, const estimation::OrientationScores& scores, int best) override {
    step_ = step;
    best_ = best;
    probability_ = scores.fit_probability[best];
  }
  void finish() {
    if (terminal_) std::cerr << "\n";
  }

 private:
  using Clock = std::chrono::steady_clock;
  void show(const std::string& node, const std::string& text, bool keep = false) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - started_).count();
    std::ostringstream line;
    line << std::fixed << std::setprecision(1) << "[" << elapsed << " s] step " << step_
         << " of 10";
    if (best_ >= 0) line << std::setprecision(2) << ", best " << best_ << " p=" << probability_;
    line << " | " << node << ": " << text;
    if (terminal_) {
      std::string shown = line.str().substr(0, 150);
      std::cerr << "\r\033[K" << shown << (keep ? "\n" : "") << std::flush;
    } else {
      std::cerr << line.str() << "\n";
    }
  }
  bool terminal_;
  Clock::time_point started_;
  int step_ = 0;
  int best_ = -1;
  double probability_ = 0.0;
};

// One row per exploration step in run.sqlite, beside the executive's transitions table.
class StepRecorder final : public nodes::MissionListener {
 public:
  explicit StepRecorder(const std::string& path) {
    if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) {
      throw std::runtime_error("cannot open " + path + ": " + sqlite3_errmsg(db_));
    }
    exec(
        "CREATE TABLE IF NOT EXISTS exploration_steps(step INTEGER, section_axis TEXT, "
        "points INTEGER, length_scale REAL, signal_variance REAL, noise_variance REAL, "
        "best_orientation INTEGER, best_fit_probability REAL, chosen_orientation INTEGER, "
        "chosen_policy TEXT, chosen_mean REAL, chosen_stddev REAL, chosen_acquisition REAL)");
    exec("CREATE TABLE IF NOT EXISTS mission_notes(node TEXT, failed INTEGER, text TEXT)");
  }
  ~StepRecorder() override {
    flushStep();
    sqlite3_close(db_);
  }
  StepRecorder(const StepRecorder&) = delete;
  StepRecorder& operator=(const StepRecorder&) = delete;

  void note(const std::string& node, const std::string& text) override { addNote(node, 0, text); }
  void failed(const std::string& node, const std::string& reason) override {
    addNote(node, 1, reason);
  }
  void explored(int step, const robot::SensedSection& section) override {
    flushStep();
    row_ = nlohmann::json::object();
    row_["step"] = step;
    std::ostringstream axis;
    axis << section.axis.transpose();
    row_["section_axis"] = axis.str();
  }
  void beliefUpdated(int /*step*/, const estimation::ShapeBelief& belief) override {
    row_["points"] = belief.pointCount();
    row_["length_scale"] = belief.hyperparameters().length_scale;
    row_["signal_variance"] = belief.hyperparameters().signal_variance;
    row_["noise_variance"] = belief.hyperparameters().noise_variance;
  }
  void scored(int /*step*/, const estimation::OrientationScores& scores, int best) override {
    row_["best_orientation"] = best;
    row_["best_fit_probability"] = scores.fit_probability[best];
  }
  void selected(int /*step*/, const estimation::SectionChoice& choice) override {
    row_["chosen_orientation"] = choice.orientation_index;
    row_["chosen_policy"] = choice.policy;
    row_["chosen_mean"] = choice.orientation_mean;
    row_["chosen_stddev"] = choice.orientation_stddev;
    row_["chosen_acquisition"] = choice.orientation_acquisition;
  }

 private:
  void exec(const std::string& sql) {
    char* message = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message) != SQLITE_OK) {
      const std::string text = message ? message : "unknown";
      sqlite3_free(message);
      throw std::runtime_error("run.sqlite: " + text);
    }
  }
  void addNote(const std::string& node, int failed, const std::string& text) {
    sqlite3_stmt* statement = nullptr;
    sqlite3_prepare_v2(db_, "INSERT INTO mission_notes VALUES(?,?,?)", -1, &statement, nullptr);
    sqlite3_bind_text(statement, 1, node.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_int(statement, 2, failed);
    sqlite3_bind_text(statement, 3, text.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_step(statement);
    sqlite3_finalize(statement);
  }
  void flushStep() {
    if (row_.empty()) return;
    static const char* const kColumns[] = {"step",
                                           "section_axis",
                                           "points",
                                           "length_scale",
                                           "signal_variance",
                                           "noise_variance",
                                           "best_orientation",
                                           "best_fit_probability",
                                           "chosen_orientation",
                                           "chosen_policy",
                                           "chosen_mean",
                                           "chosen_stddev",
                                           "chosen_acquisition"};
    sqlite3_stmt* statement = nullptr;
    sqlite3_prepare_v2(db_, "INSERT INTO exploration_steps VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?)", -1,
                       &statement, nullptr);
    int index = 1;
    for (const char* column : kColumns) {
      const auto it = row_.find(column);
      if (it == row_.end()) {
        sqlite3_bind_null(statement, index);
      } else if (it->is_string()) {
        sqlite3_bind_text(statement, index, it->get<std::string>().c_str(), -1, SQLITE_TRANSIENT);
      } else if (it->is_number_integer()) {
        sqlite3_bind_int64(statement, index, it->get<std::int64_t>());
      } else {
        sqlite3_bind_double(statement, index, it->get<double>());
      }
      ++index;
    }
    sqlite3_step(statement);
    sqlite3_finalize(statement);
    row_ = nlohmann::json::object();
  }
  sqlite3* db_ = nullptr;
  nlohmann::json row_ = nlohmann::json::object();
};

// The last scoring pass, for the score map: per orientation its mean, spread and fit
// probability (not the per-sample scores, which are megabytes per pass).
class LastScoring final : public nodes::MissionListener {
 public:
  void scored(int step, const estimation::OrientationScores& scores, int best) override {
    step_ = step;
    best_ = best;
    samples_ = static_cast<int>(scores.per_sample.cols());
    scores_.mean = scores.mean;
    scores_.stddev = scores.stddev;
    scores_.fit_probability = scores.fit_probability;
  }
  [[nodiscard]] bool any() const { return best_ >= 0; }
  [[nodiscard]] int step() const { return step_; }
  [[nodiscard]] int best() const { return best_; }
  [[nodiscard]] int samples() const { return samples_; }
  [[nodiscard]] const estimation::OrientationScores& scores() const { return scores_; }

 private:
  int step_ = 0;
  int best_ = -1;
  int samples_ = 0;
  estimation::OrientationScores scores_;
};

void writeScoreMap(const std::filesystem::path& out, const evaluation::MissionSpec& spec,
                   const std::string& hole_name, const LastScoring& last) {
  if (!last.any()) return;
  std::ostringstream title;
  title << "Orientation scores at step " << last.step() << " (" << evaluation::toString(spec.mode)
        << ") against " << hole_name << ", " << last.samples() << " samples";
  writeOrientationScoreMap(spec.scorer->orientations(), last.scores(), last.best(), title.str(),
                           (out / "score_map.png").string());
}

void writeOutputs(const std::filesystem::path& out, const evaluation::MissionSpec& spec,
                  const evaluation::MissionOutcome& outcome,
                  const evaluation::MissionDiagnosis& diagnosis) {
  nlohmann::json report;
  report["mode"] = outcome.mode;
  report["tree"] = spec.tree_path;
  report["grasp"] = spec.grasp;
  report["seed"] = spec.seed;
  report["tree_status"] = std::string(bt::toString(outcome.tree_status));
  report["steps"] = outcome.steps;
  report["success"] = outcome.success;
  report["insertion_error_m"] = outcome.achieved_error;
  report["chosen_orientation_error_m"] = outcome.chosen_error;
  report["best_orientation"] = outcome.best_orientation;
  report["best_fit_probability"] = outcome.best_fit_probability;
  report["failed_node"] = outcome.failed_node;
  report["failure_stage"] = outcome.failure_stage;
  report["failure_reason"] = outcome.failure_reason;
  report["wall_seconds"] = outcome.wall_seconds;
  report["simulated_seconds"] = outcome.simulated_seconds;
  report["stage_seconds"] = outcome.stage_seconds;
  report["lost_in"] = diagnosis.stage;
  report["diagnosis"] = diagnosis.explanation;
  if (diagnosis.cloud.points > 0) {
    report["cloud_median_distance_m"] = diagnosis.cloud.median;
    report["cloud_beyond_share"] = diagnosis.cloud.beyond_share;
  }
  report["truth_note"] =
      "success, the errors and the diagnosis come from the simulator's truth after the tree "
      "finished";
  std::ofstream(out / "report.json") << report.dump(2) << "\n";
  if (outcome.cloud.cols() > 0) geometry::writePly((out / "cloud.ply").string(), outcome.cloud);
  if (outcome.belief) {
    const auto grid = estimation::DirectionGrid::latLong(64, 32);
    const geometry::TriangleMesh mean = outcome.belief->meanMesh(grid);
    geometry::writePly((out / "mean_mesh.ply").string(), mean.vertices, mean.faces);
  }
  if (outcome.cloud.cols() > 0) {
    figures::ReconstructionFigure figure;
    figure.title = "tactex run: sensed points (" + outcome.mode + ") over the true object";
    figure.reconstructed_m = outcome.cloud;
    figure.truth_vertices_m = outcome.estimated_from_true * spec.task.mesh.vertices;
    figure.truth_faces = spec.task.mesh.faces;
    figures::writeReconstructionFigure(figure, (out / "reconstruction.png").string());
  }
}

}  // namespace

int runRun(const std::vector<std::string>& args) {
  const ParsedArgs parsed = parseArgs(args,
                                      {"--object", "--mesh", "--hole", "--grasp", "--seed", "--sim",
                                       "--noise-depth", "--noise-cloud", "--slip", "--out"},
                                      {});
  if (parsed.positional.size() > 1) throw UsageError("at most one TREE.xml");
  evaluation::MissionSpec spec;
  spec.tree_path = parsed.positional.empty() ? defaultTree() : parsed.positional[0];
  if (parsed.has("--mesh") != parsed.has("--hole")) {
    throw UsageError("--mesh and --hole go together");
  }
  std::string hole_name;
  if (parsed.has("--mesh")) {
    if (parsed.has("--object")) throw UsageError("--object or --mesh/--hole, not both");
    spec.task.mesh = geometry::loadObjectMesh(*parsed.value("--mesh"));
    spec.task.hole = robot::readHoleFile(*parsed.value("--hole"));
    hole_name = std::filesystem::path(*parsed.value("--hole")).filename().string();
  } else {
    const std::uint64_t object = parsed.count("--object", 0);
    if (object > 14) throw UsageError("--object " + std::to_string(object) + ": expected 0..14");
    spec.task = sim::canonicalTask(static_cast<int>(object));
    hole_name = "object " + std::to_string(object) + "'s hole";
  }
  spec.grasp = static_cast<int>(parsed.count("--grasp", 0));
  spec.seed = parsed.count("--seed", 1);
  spec.mode = evaluation::parseSensingMode(parsed.value("--sim").value_or("dynamic"));
  spec.depth_noise = parseNoise(parsed, "--noise-depth");
  spec.cloud_noise = parseNoise(parsed, "--noise-cloud");
  spec.slip = parsed.real("--slip", 0.0);
  spec.validate();
  // Built here rather than inside the mission, so the score map has its orientation grid.
  spec.scorer = evaluation::paperModeScorerModel(spec.task);

  const std::filesystem::path out = parsed.value("--out").value_or("tactex_run");
  std::filesystem::create_directories(out);
  const std::string database = (out / "run.sqlite").string();
  std::filesystem::remove(database);
  auto progress = std::make_shared<RunProgress>(isatty(STDERR_FILENO) != 0);
  auto recorder = std::make_shared<StepRecorder>(database);
  auto last_scoring = std::make_shared<LastScoring>();
  spec.listeners = {progress, recorder, last_scoring};
  spec.attach_to_tree = [&database](bt::Tree& tree) -> std::shared_ptr<void> {
    return std::make_shared<bt::SqliteLogger>(tree, database);
  };
  const evaluation::MissionOutcome outcome = evaluation::runSimulatedMission(spec);
  progress->finish();
  recorder.reset();
  spec.listeners.clear();
  const evaluation::MissionDiagnosis diagnosis =
      evaluation::diagnoseMission(outcome, spec.task.mesh, spec.success_error);
  writeOutputs(out, spec, outcome, diagnosis);
  writeScoreMap(out, spec, hole_name, *last_scoring);
  std::cout << outcome.summary() << "\n";
  if (!diagnosis.stage.empty()) {
    std::cout << "lost in " << diagnosis.stage << ": " << diagnosis.explanation << "\n";
  }
  return outcome.success ? 0 : 1;
}

}  // namespace tactex::cli
