// Speed of the insertion mission (issue 13), in Release on this machine:
//
// One decision, at the belief of step 5: what the nodes do between two explorations. The data
// come from a real mission: five exploration steps of the ideal mode (canonical object 0,
// grasp 0, seed 1) through the mission nodes, with no stop and no insertion, recording the
// beliefs of steps 4 and 5 (counters: `sensed` points by step 5, `points` the belief keeps,
// UpdateBelief's max_points). Each part is timed alone, then all of them in a row:
//   BeliefUpdate  UpdateBelief's fit: the step-5 belief's points, warm-started from step 4
//   Sampling      ScoreOrientations' 64 joint surface samples of the step-5 belief
//   Scoring       FitScorer::scoreOrientations over every orientation of the tilt grid
//   Acquisition   SelectSection's choice: estimation::acquire with ucb, lambda 1
//   Decision      the four in a row
//
// The whole kinematic mission: evaluation::runSimulatedMission with the shipped tree
// (trees/insert_unknown_object.xml), canonical object 0, grasp 0, seed 1, in the CVODE world
// with tactile reconstruction. Its wall time, the steps it made, and per stage the share of the
// wall time (%, from MissionOutcome::stage_seconds); "setup" is what lies outside every stage:
// the world, the scoring model, loading the tree, and the truth afterwards.
//
// The campaign's missions, as a campaign worker runs them (evaluation::runCampaignMission, one
// task and scorer model per object, the deployable protocol): canonical objects 0-2, K of the
// 72 grasps spread evenly (the second argument), the shipped `bo` and `random` trees, in the
// ideal or the kinematic mode (the first argument: 0 ideal, 1 kinematic). Counters: the CPU
// seconds of the process per mission (median and mean, preparing the objects excluded), the
// missions per CPU second, per stage the share of the missions' wall time, and the full
// campaign's estimate: 15 x 72 x 4 missions at the mean CPU cost on two workers (full_2w_min,
// minutes; it assumes the two workers scale perfectly). Every mission's outcome goes to stderr
// (steps, success, insertion error, CPU seconds), so runs before and after a change compare.
//
// BLAS runs on one thread per worker, as in the tactex program, so everything runs on the
// main thread: Time and CPU agree on an idle machine, and CPU is the figure to read on a
// shared one.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "tactex/control/insertion_clearance.hpp"
#include "tactex/estimation/linear_algebra_threads.hpp"
#include "tactex/estimation/scoring/acquisition.hpp"
#include "tactex/estimation/scoring/fit_scorer.hpp"
#include "tactex/evaluation/campaign_runner.hpp"
#include "tactex/evaluation/paper_mode_mission.hpp"
#include "tactex/evaluation/simulated_mission.hpp"
#include "tactex/sim/canonical_objects.hpp"

namespace {

using namespace tactex;

constexpr int kDecisionStep = 5;
constexpr int kSamples = 64;  // what the shipped trees give ScoreOrientations

const std::string kTrees = std::string(TACTEX_SOURCE_DIR) + "/trees";

// Five exploration steps (kDecisionStep) of the mission nodes, each followed by the UCB choice
// of the next section, 64 samples (kSamples) per scoring as in the shipped trees; a
// reorientation that fails leaves the object where it is, and the step explores there (the
// shipped tree would retry instead). @TREES@ stands for the shipped trees' folder.
constexpr const char* kFiveStepTree = R"(<root BTCPP_format="4" main_tree_to_execute="FiveSteps">
  <include path="@TREES@/subtrees/reorient_to_target.xml"/>
  <BehaviorTree ID="FiveSteps">
    <Sequence>
      <Script code="has_section := false"/>
      <Grasp/>
      <Repeat num_cycles="5">
        <Sequence>
          <ForceSuccess _skipIf="!has_section">
            <SubTree ID="ReorientToTarget" target="{section}" reason="{reason}"/>
          </ForceSuccess>
          <ExploreSection points="{points}"/>
          <UpdateBelief points="{points}" previous="{belief}" belief="{belief}"/>
          <ScoreOrientations belief="{belief}" samples="64" scores="{scores}"/>
          <SelectSection scores="{scores}" target="{section}" policy="ucb" lambda="1"/>
          <Script code="has_section := true"/>
        </Sequence>
      </Repeat>
    </Sequence>
  </BehaviorTree>
</root>
)";

std::string fiveStepTree() {
  std::string text = kFiveStepTree;
  const std::string placeholder = "@TREES@";
  text.replace(text.find(placeholder), placeholder.size(), kTrees);
  return text;
}

// Keeps the beliefs the decision at step 5 starts from and ends with.
class BeliefRecorder final : public nodes::MissionListener {
 public:
  void beliefUpdated(int step, const estimation::ShapeBelief& belief) override {
    if (step == kDecisionStep - 1) previous = std::make_shared<estimation::ShapeBelief>(belief);
    if (step == kDecisionStep) current = std::make_shared<estimation::ShapeBelief>(belief);
  }
  void explored(int step, const robot::SensedSection& section) override {
    if (step == kDecisionStep) sensed_points = static_cast<int>(section.all_points.cols());
  }
  std::shared_ptr<const estimation::ShapeBelief> previous;
  std::shared_ptr<const estimation::ShapeBelief> current;
  int sensed_points = 0;  // before UpdateBelief keeps a subset (its max_points)
};

// Everything one decision at step 5 starts from.
struct DecisionInput {
  std::shared_ptr<const estimation::FitScorerModel> model;
  std::shared_ptr<const estimation::ShapeBelief> previous;  // step 4's fit
  std::shared_ptr<const estimation::ShapeBelief> current;   // step 5's fit
  Eigen::Matrix3Xd points;  // the points step 5's belief was fitted on (object frame)
  int sensed_points = 0;    // the points sensed by step 5
  int steps = 0;
};

const DecisionInput& decisionInput() {
  static const DecisionInput input = [] {
    evaluation::MissionSpec spec;
    const std::filesystem::path tree =
        std::filesystem::temp_directory_path() /
        ("tactex_mission_bench_" + std::to_string(getpid()) + ".xml");
    std::ofstream(tree) << fiveStepTree();
    spec.tree_path = tree.string();
    spec.task = sim::canonicalTask(0);
    spec.mode = evaluation::SensingMode::kIdeal;
    spec.scorer = evaluation::paperModeScorerModel(spec.task);
    auto recorder = std::make_shared<BeliefRecorder>();
    spec.listeners = {recorder};
    const evaluation::MissionOutcome outcome = evaluation::runSimulatedMission(spec);
    std::filesystem::remove(tree);
    if (!recorder->current || !recorder->previous) {
      throw std::runtime_error("the five-step ideal mission stopped after " +
                               std::to_string(outcome.steps) + " steps: " + outcome.summary());
    }
    DecisionInput result;
    result.model = spec.scorer;
    result.previous = recorder->previous;
    result.current = recorder->current;
    // centre + r u for every ray the belief holds: its own (subsampled) points.
    result.points = (result.current->directions().array().rowwise() *
                     result.current->radii().transpose().array())
                        .matrix();
    result.points.colwise() += result.current->centre();
    result.steps = outcome.steps;
    result.sensed_points = recorder->sensed_points;
    return result;
  }();
  return input;
}

void decisionCounters(benchmark::State& state, const DecisionInput& input) {
  state.counters["points"] = static_cast<double>(input.points.cols());
  state.counters["sensed"] = input.sensed_points;
  state.counters["samples"] = kSamples;
  state.counters["orientations"] = input.model->orientations().size();
}

// UpdateBelief: a copy of the last belief, refitted on the new points.
estimation::ShapeBelief updateBelief(const DecisionInput& input, std::mt19937_64& rng) {
  estimation::ShapeBelief belief = *input.previous;
  belief.fit(input.points, rng);
  return belief;
}

estimation::SurfaceSamples sampleBelief(const estimation::ShapeBelief& belief,
                                        const DecisionInput& input, std::mt19937_64& rng) {
  estimation::SurfaceSamples samples = belief.sample(input.model->sharedGrid(), kSamples, rng);
  samples.holdRadiiAtLeast();
  return samples;
}

estimation::AcquisitionSettings ucb() {
  estimation::AcquisitionSettings settings;
  settings.policy = "ucb";
  settings.lambda = 1.0;
  return settings;
}

void BM_BeliefUpdate(benchmark::State& state) {
  const DecisionInput& input = decisionInput();
  std::mt19937_64 rng(1);
  for (auto _ : state) {
    estimation::ShapeBelief belief = updateBelief(input, rng);
    benchmark::DoNotOptimize(belief.hyperparameters().length_scale);
  }
  decisionCounters(state, input);
}
BENCHMARK(BM_BeliefUpdate)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Sampling(benchmark::State& state) {
  const DecisionInput& input = decisionInput();
  std::mt19937_64 rng(2);
  for (auto _ : state) {
    estimation::SurfaceSamples samples = sampleBelief(*input.current, input, rng);
    benchmark::DoNotOptimize(samples.radius.data());
  }
  decisionCounters(state, input);
}
BENCHMARK(BM_Sampling)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Scoring(benchmark::State& state) {
  const DecisionInput& input = decisionInput();
  std::mt19937_64 rng(3);
  const estimation::SurfaceSamples samples = sampleBelief(*input.current, input, rng);
  estimation::FitScorer scorer(input.model);
  estimation::OrientationScores scores;
  for (auto _ : state) {
    scorer.scoreOrientations(samples, scores);
    benchmark::DoNotOptimize(scores.mean.data());
  }
  decisionCounters(state, input);
}
BENCHMARK(BM_Scoring)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Acquisition(benchmark::State& state) {
  const DecisionInput& input = decisionInput();
  std::mt19937_64 rng(4);
  const estimation::SurfaceSamples samples = sampleBelief(*input.current, input, rng);
  estimation::FitScorer scorer(input.model);
  const estimation::OrientationScores scores = scorer.scoreOrientations(samples);
  const estimation::AcquisitionSettings settings = ucb();
  for (auto _ : state) {
    const estimation::SectionChoice choice =
        estimation::acquire(scorer, scores, samples, settings, rng);
    benchmark::DoNotOptimize(choice.orientation_index);
  }
  decisionCounters(state, input);
}
BENCHMARK(BM_Acquisition)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Decision(benchmark::State& state) {
  const DecisionInput& input = decisionInput();
  std::mt19937_64 rng(5);
  estimation::FitScorer scorer(input.model);
  estimation::OrientationScores scores;
  const estimation::AcquisitionSettings settings = ucb();
  for (auto _ : state) {
    const estimation::ShapeBelief belief = updateBelief(input, rng);
    const estimation::SurfaceSamples samples = sampleBelief(belief, input, rng);
    scorer.scoreOrientations(samples, scores);
    const estimation::SectionChoice choice =
        estimation::acquire(scorer, scores, samples, settings, rng);
    benchmark::DoNotOptimize(choice.orientation_index);
  }
  decisionCounters(state, input);
  state.counters["mission_steps"] = input.steps;
}
BENCHMARK(BM_Decision)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_KinematicMission(benchmark::State& state) {
  evaluation::MissionSpec spec;
  spec.tree_path = kTrees + "/insert_unknown_object.xml";
  spec.task = sim::canonicalTask(0);
  spec.grasp = 0;
  spec.seed = 1;
  spec.mode = evaluation::SensingMode::kKinematic;
  evaluation::MissionOutcome outcome;
  for (auto _ : state)
    outcome = evaluation::runSimulatedMission(spec);
  double staged = 0.0;
  for (const auto& [stage, seconds] : outcome.stage_seconds) {
    state.counters[stage + "%"] = 100.0 * seconds / outcome.wall_seconds;
    staged += seconds;
  }
  state.counters["setup%"] = 100.0 * (outcome.wall_seconds - staged) / outcome.wall_seconds;
  state.counters["steps"] = outcome.steps;
  state.counters["simulated_s"] = outcome.simulated_seconds;
  state.SetLabel(outcome.success ? "success" : "failure in " + outcome.failure_stage);
}
// One mission is several seconds and deterministic for its seed: one iteration, repeated.
BENCHMARK(BM_KinematicMission)
    ->Iterations(1)
    ->Repetitions(3)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

// CheckClearance's work: control::checkInsertionClearance on canonical tasks 0-3, their true
// meshes turned 0, 3, 6 and 11 degrees about x from the target, so that some pass and some jam
// (counters: checks, passes, and per check the mean CPU ms). Every report goes to stderr at full
// precision, so implementations compare.
void BM_InsertionClearance(benchmark::State& state) {
  struct Case {
    geometry::TriangleMesh mesh;
    Eigen::Quaterniond orientation;
    robot::HolePlate plate;
  };
  std::vector<Case> cases;
  for (int object = 0; object < 4; ++object) {
    const sim::InsertionTask task = sim::canonicalTask(object);
    for (double tilt : {0.0, 0.05, 0.1, 0.2}) {
      Case c{task.mesh,
             Eigen::Quaterniond(Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX())) * task.target,
             robot::HolePlate{}};
      c.plate.hole = task.hole;
      cases.push_back(std::move(c));
    }
  }
  int passes = 0;
  static bool printed = false;  // once per process: Google Benchmark calls this more than once
  for (auto _ : state) {
    passes = 0;
    for (const Case& c : cases) {
      const control::ClearanceReport report =
          control::checkInsertionClearance(c.mesh, c.orientation, c.plate);
      passes += report.passes ? 1 : 0;
      if (!printed) {
        std::fprintf(stderr, "clearance: passes %d clearance %.17g depth %.17g height %.17g\n",
                     report.passes ? 1 : 0, report.min_clearance, report.interference_depth,
                     report.critical_height);
      }
    }
    printed = true;
  }
  state.counters["checks"] = static_cast<double>(cases.size());
  state.counters["passes"] = passes;
}
BENCHMARK(BM_InsertionClearance)->Unit(benchmark::kSecond)->MinTime(5.0);

double processCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

void BM_CampaignMissions(benchmark::State& state) {
  evaluation::CampaignConfig config;
  config.policies = {{"bo", kTrees + "/insert_unknown_object.xml"},
                     {"random", kTrees + "/baselines/random.xml"}};
  config.objects = {0, 1, 2};
  config.grasps = static_cast<int>(state.range(1));
  config.mode =
      state.range(0) == 0 ? evaluation::SensingMode::kIdeal : evaluation::SensingMode::kKinematic;
  const std::vector<evaluation::CampaignMission> missions = evaluation::campaignMissions(config);
  std::vector<double> cpu;
  std::map<std::string, double> stage_wall;
  double wall = 0.0;
  int successes = 0;
  int steps = 0;
  for (auto _ : state) {
    cpu.clear();
    stage_wall.clear();
    wall = 0.0;
    successes = 0;
    steps = 0;
    std::uint64_t prepared_object = ~std::uint64_t{0};
    sim::InsertionTask task;
    std::shared_ptr<const estimation::FitScorerModel> model;
    for (const evaluation::CampaignMission& mission : missions) {
      if (mission.object != prepared_object) {
        task = evaluation::campaignTask(config.tasks, mission.object);
        model = evaluation::paperModeScorerModel(task);
        prepared_object = mission.object;
      }
      const double before = processCpuSeconds();
      const evaluation::MissionRecord record =
          evaluation::runCampaignMission(config, mission, task, model);
      cpu.push_back(processCpuSeconds() - before);
      wall += record.wall_seconds;
      for (const auto& [stage, seconds] : record.stage_wall_seconds)
        stage_wall[stage] += seconds;
      successes += record.success ? 1 : 0;
      steps += record.steps;
      std::fprintf(stderr, "object %d grasp %2d %-6s steps %2d %s error %.6f mm cpu %.2f s%s%s\n",
                   static_cast<int>(mission.object), mission.grasp, record.policy.c_str(),
                   record.steps, record.success ? "success" : "failure",
                   record.insertion_error * 1e3, cpu.back(), record.detail.empty() ? "" : " | ",
                   record.detail.c_str());
    }
  }
  double total_cpu = 0.0;
  for (double seconds : cpu)
    total_cpu += seconds;
  const double mean_cpu = total_cpu / static_cast<double>(cpu.size());
  state.counters["missions"] = static_cast<double>(cpu.size());
  state.counters["cpu_s_median"] = median(cpu);
  state.counters["cpu_s_mean"] = mean_cpu;
  state.counters["missions_per_cpu_s"] = 1.0 / mean_cpu;
  state.counters["full_2w_min"] = 15.0 * 72.0 * 4.0 * mean_cpu / 2.0 / 60.0;
  state.counters["successes"] = successes;
  state.counters["steps"] = steps;
  double staged = 0.0;
  for (const auto& [stage, seconds] : stage_wall) {
    state.counters[stage + "%"] = 100.0 * seconds / wall;
    staged += seconds;
  }
  state.counters["setup%"] = 100.0 * (wall - staged) / wall;
}
// Minutes per run: one iteration. Ideal: 3 objects x 4 grasps x 2 trees; kinematic: x 2 grasps.
BENCHMARK(BM_CampaignMissions)
    ->Args({0, 4})
    ->Args({1, 2})
    ->ArgNames({"kinematic", "grasps"})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

// The tactex program's BLAS policy (one thread per worker), so the mission runs as `tactex run`
// runs it.
int main(int argc, char** argv) {
  tactex::estimation::useLinearAlgebraThreadPolicy();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
