// EVALUATION program (reads ground truth through tactex::evaluation): tunes the UCB weight
// lambda of the acquisition on insertion tasks outside the canonical 15, in paper mode (oracle
// slab sensing, success = true insertion error below 3 mm), and compares it with the
// baselines. Every policy runs the same (task, initial grasp) pairs from the same seed, so the
// comparison is paired.
//
//   tactex_lambda_sweep [--tasks N] [--first-seed S] [--grasps G] [--threads T]
//                       [--policies ucb:0.5,ucb:1,exploit,explore,random] [--csv FILE]
//                       [--trace]   (every step of every mission on stderr)
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tactex/evaluation/paper_mode_mission.hpp"

namespace {

using tactex::estimation::AcquisitionSettings;
using tactex::evaluation::ExploredSection;
using tactex::evaluation::PaperModeResult;
using tactex::evaluation::PaperModeSettings;
using tactex::evaluation::PaperModeTask;

struct SweepOptions {
  int tasks = 8;
  std::uint64_t first_seed = 1000;
  int grasps = 6;  // spread evenly over the paper's 72
  int threads = 1;
  std::vector<AcquisitionSettings> policies;
  std::string csv;
  bool trace = false;
};

std::string label(const AcquisitionSettings& policy) {
  if (policy.policy != "ucb") return policy.policy;
  std::ostringstream out;
  out << "ucb:" << policy.lambda;
  return out.str();
}

// "NAME" or "ucb:LAMBDA"; NAME is any registered policy or alias.
AcquisitionSettings parsePolicy(const std::string& text) {
  const std::size_t colon = text.find(':');
  try {
    AcquisitionSettings settings;
    settings.policy =
        tactex::estimation::acquisitionPolicies().canonicalName(text.substr(0, colon));
    if (colon != std::string::npos) {
      if (settings.policy != "ucb") {
        throw std::invalid_argument("only ucb takes a lambda, got '" + text + "'");
      }
      AcquisitionSettings::parameters().set(settings, "lambda", text.substr(colon + 1));
    }
    return settings;
  } catch (const std::invalid_argument& refusal) {
    throw std::invalid_argument(std::string("--policies: ") + refusal.what());
  }
}

std::vector<AcquisitionSettings> parsePolicies(const std::string& list) {
  std::vector<AcquisitionSettings> policies;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ','))
    policies.push_back(parsePolicy(item));
  if (policies.empty()) throw std::invalid_argument("--policies: empty list");
  return policies;
}

SweepOptions parseOptions(int argc, char** argv) {
  SweepOptions options;
  options.policies = parsePolicies("ucb:0.25,ucb:0.5,ucb:1,ucb:2,ucb:4,exploit,explore,random");
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--trace") {
      options.trace = true;
      continue;
    }
    if (i + 1 >= argc) throw std::invalid_argument(flag + " expects a value");
    const std::string value = argv[++i];
    if (flag == "--tasks") {
      options.tasks = std::stoi(value);
    } else if (flag == "--first-seed") {
      options.first_seed = std::stoull(value);
    } else if (flag == "--grasps") {
      options.grasps = std::stoi(value);
    } else if (flag == "--threads") {
      options.threads = std::stoi(value);
    } else if (flag == "--policies") {
      options.policies = parsePolicies(value);
    } else if (flag == "--csv") {
      options.csv = value;
    } else {
      throw std::invalid_argument("unknown flag " + flag);
    }
  }
  if (options.tasks < 1 || options.grasps < 1 || options.grasps > 72 || options.threads < 1) {
    throw std::invalid_argument("--tasks and --threads must be >= 1, --grasps in 1..72");
  }
  return options;
}

// Held-out task seeds: from first_seed upwards, skipping the canonical evaluation set.
std::vector<std::uint64_t> heldOutSeeds(const SweepOptions& options) {
  const std::vector<std::uint64_t>& canonical = tactex::sim::canonicalSeeds();
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t seed = options.first_seed; static_cast<int>(seeds.size()) < options.tasks;
       ++seed) {
    if (std::find(canonical.begin(), canonical.end(), seed) == canonical.end()) {
      seeds.push_back(seed);
    }
  }
  return seeds;
}

struct Mission {
  int task = 0;
  int grasp = 0;  // index into the 72 initial grasps
  int policy = 0;
};

struct Outcome {
  bool success = false;
  int steps = 0;
};

void printSteps(const PaperModeResult& result) {
  for (std::size_t k = 0; k < result.history.size(); ++k) {
    const tactex::evaluation::PaperModeStep& step = result.history[k];
    std::fprintf(stderr,
                 "  step %zu: %d points, best orientation %d: fit probability %.2f, true error "
                 "%.2f mm; next section %.1f mm (mean %.2f sd %.2f mm)\n",
                 k + 1, step.points, step.best_orientation, step.best_fit_probability,
                 1e3 * step.best_true_error, 1e3 * step.next.section_height,
                 1e3 * step.next.section_mean, 1e3 * step.next.section_stddev);
  }
}

// Runs every mission on `threads` workers. Each task's scoring model is built once, by the
// first worker that needs it, and shared; each worker scores through its own PaperModeTask.
std::vector<Outcome> runAll(const SweepOptions& options, const std::vector<std::uint64_t>& seeds,
                            const std::vector<Mission>& missions) {
  std::vector<tactex::sim::InsertionTask> tasks;
  for (const std::uint64_t seed : seeds) {
    tasks.push_back(tactex::sim::generateTask(seed));
    if (options.trace) {
      std::fprintf(stderr, "task %llu: best candidate orientation's true error %.2f mm\n",
                   static_cast<unsigned long long>(seed),
                   1e3 * tactex::evaluation::bestCandidateError(tasks.back()));
    }
  }
  std::vector<std::shared_ptr<const tactex::estimation::FitScorerModel>> models(tasks.size());
  std::vector<std::once_flag> model_built(tasks.size());
  const auto modelOf = [&](int task) {
    const auto t = static_cast<std::size_t>(task);
    std::call_once(model_built[t],
                   [&] { models[t] = tactex::evaluation::paperModeScorerModel(tasks[t]); });
    return models[t];
  };
  const std::vector<ExploredSection> grasps = tactex::evaluation::initialGrasps();
  std::vector<Outcome> outcomes(missions.size());
  std::atomic<std::size_t> next{0};
  std::mutex print_mutex;
  const auto worker = [&] {
    std::map<int, PaperModeTask> built;
    for (std::size_t m = next++; m < missions.size(); m = next++) {
      const Mission& mission = missions[m];
      auto it = built.find(mission.task);
      if (it == built.end()) {
        it = built.emplace(mission.task, PaperModeTask(tasks[mission.task], modelOf(mission.task)))
                 .first;
      }
      PaperModeSettings settings;
      settings.acquisition = options.policies[mission.policy];
      // The same draws for every policy on one (task, grasp): a paired comparison.
      std::mt19937_64 rng(seeds[mission.task] * 1000003ULL + mission.grasp);
      const PaperModeResult result = it->second.run(grasps[mission.grasp], settings, rng);
      outcomes[m] = {result.success, result.steps};
      const std::lock_guard<std::mutex> lock(print_mutex);
      if (options.trace) printSteps(result);
      std::fprintf(stderr, "task %llu grasp %2d %-10s %s in %d steps\n",
                   static_cast<unsigned long long>(seeds[mission.task]), mission.grasp,
                   label(settings.acquisition).c_str(), result.success ? "fits" : "fails",
                   result.steps);
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(options.threads));
  for (int t = 0; t < options.threads; ++t)
    pool.emplace_back(worker);
  for (std::thread& thread : pool)
    thread.join();
  return outcomes;
}

struct PolicySummary {
  std::vector<double> steps;  // per (task, grasp), in mission order
  int successes = 0;
};

double mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (const double v : values)
    sum += v;
  return sum / static_cast<double>(values.size());
}

// Paired t statistic of a - b (negative: a needs fewer steps).
double pairedT(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> difference(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    difference[i] = a[i] - b[i];
  const double m = mean(difference);
  double sum_squares = 0.0;
  for (const double d : difference)
    sum_squares += (d - m) * (d - m);
  const double n = static_cast<double>(difference.size());
  const double standard_error = std::sqrt(sum_squares / (n - 1.0) / n);
  return standard_error > 0.0 ? m / standard_error : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const SweepOptions options = parseOptions(argc, argv);
    const std::vector<std::uint64_t> seeds = heldOutSeeds(options);
    std::vector<Mission> missions;
    for (int t = 0; t < options.tasks; ++t) {
      for (int g = 0; g < options.grasps; ++g) {
        for (int p = 0; p < static_cast<int>(options.policies.size()); ++p) {
          missions.push_back({t, g * 72 / options.grasps, p});
        }
      }
    }
    const std::vector<Outcome> outcomes = runAll(options, seeds, missions);

    std::vector<PolicySummary> summary(options.policies.size());
    std::ofstream csv;
    if (!options.csv.empty()) {
      csv.open(options.csv);
      if (!csv) throw std::runtime_error("cannot write " + options.csv);
      csv << "task_seed,grasp,policy,success,steps\n";
    }
    for (std::size_t m = 0; m < missions.size(); ++m) {
      PolicySummary& policy = summary[static_cast<std::size_t>(missions[m].policy)];
      policy.steps.push_back(outcomes[m].steps);
      policy.successes += outcomes[m].success ? 1 : 0;
      if (csv) {
        csv << seeds[missions[m].task] << ',' << missions[m].grasp << ','
            << label(options.policies[missions[m].policy]) << ',' << outcomes[m].success << ','
            << outcomes[m].steps << '\n';
      }
    }
    std::size_t best = 0;
    for (std::size_t p = 1; p < summary.size(); ++p) {
      if (mean(summary[p].steps) < mean(summary[best].steps)) best = p;
    }
    std::printf("%d held-out tasks x %d initial grasps, budget %d steps\n", options.tasks,
                options.grasps, PaperModeSettings{}.budget);
    std::printf("| policy | mean steps | success | paired t vs %s |\n| --- | --- | --- | --- |\n",
                label(options.policies[best]).c_str());
    for (std::size_t p = 0; p < summary.size(); ++p) {
      const auto n = static_cast<double>(summary[p].steps.size());
      std::printf("| %s | %.2f | %.0f%% | %.2f |\n", label(options.policies[p]).c_str(),
                  mean(summary[p].steps), 100.0 * summary[p].successes / n,
                  pairedT(summary[p].steps, summary[best].steps));
    }
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "tactex_lambda_sweep: " << error.what() << '\n';
    return 1;
  }
}
