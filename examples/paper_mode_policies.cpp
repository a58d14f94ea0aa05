// Comparing exploration policies in the paper's own protocol, without the controllers: each
// step senses the true surface points of the chosen section (the ideal mode's band), refits
// the shape belief, scores every candidate orientation and stops at the first step whose best
// orientation truly fits (evaluation::PaperModeTask). It isolates the policy from
// reorientation and insertion, which `tactex campaign` runs in full; the numbers in
// docs/results/paper_protocol_first_look.md came from this loop.
//
// EVALUATION code: the stopping rule reads the simulator's truth.
//
// Usage: tactex_example_paper_mode_policies SEEDS GRASPS [POLICIES]
//   SEEDS     generated tasks, e.g. 1000-1007 (sim::generateTask; keep the canonical 15 out of
//             any choice made from these numbers)
//   GRASPS    how many of the paper's 72 initial grasps, spread evenly (1..72)
//   POLICIES  comma-separated acquisition policies (default ucb,exploit,explore,random)
// Prints one line per mission (task, grasp, policy, success, steps, true error of the last best
// orientation in mm), then per policy the successes and the mean steps with failures counted
// as the budget.
#include <cstdint>
#include <cstdio>
#include <exception>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "tactex/evaluation/campaign.hpp"
#include "tactex/evaluation/grasp_grid.hpp"
#include "tactex/evaluation/paper_mode_mission.hpp"

namespace {

std::vector<std::string> splitPolicies(const std::string& text) {
  std::vector<std::string> policies;
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ','))
    policies.push_back(item);
  return policies;
}

struct PolicyTally {
  int missions = 0;
  int successes = 0;
  int steps = 0;  // failures count the budget
};

}  // namespace

int main(int argc, char** argv) {
  using namespace tactex;
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: %s SEEDS GRASPS [POLICIES]\n", argv[0]);
    return 64;
  }
  try {
    const std::vector<std::uint64_t> seeds = evaluation::parseIndexList(argv[1]);
    const std::vector<int> grasps = evaluation::evenGraspSubset(std::stoi(argv[2]));
    const std::vector<std::string> policies =
        splitPolicies(argc == 4 ? argv[3] : "ucb,exploit,explore,random");
    const std::vector<evaluation::ExploredSection> sections = evaluation::initialGrasps();
    std::map<std::string, PolicyTally> tallies;
    for (std::uint64_t seed : seeds) {
      evaluation::PaperModeTask task(sim::generateTask(seed));
      for (int grasp : grasps) {
        for (std::size_t p = 0; p < policies.size(); ++p) {
          evaluation::PaperModeSettings settings;
          settings.acquisition.policy = policies[p];
          // Every draw of the mission from what the mission is.
          std::seed_seq mission{seed, static_cast<std::uint64_t>(grasp), std::uint64_t{p}};
          std::mt19937_64 rng(mission);
          const evaluation::PaperModeResult result =
              task.run(sections[static_cast<std::size_t>(grasp)], settings, rng);
          std::printf("task %llu grasp %d %s: %s after %d steps, best misses by %.2f mm\n",
                      static_cast<unsigned long long>(seed), grasp, policies[p].c_str(),
                      result.success ? "success" : "failure", result.steps,
                      result.history.back().best_true_error * 1e3);
          std::fflush(stdout);
          PolicyTally& tally = tallies[policies[p]];
          ++tally.missions;
          tally.successes += result.success ? 1 : 0;
          tally.steps += result.success ? result.steps : settings.budget;
        }
      }
    }
    for (const std::string& policy : policies) {
      const PolicyTally& tally = tallies[policy];
      std::printf("%s: %d of %d succeed, mean steps %.2f (failures count the budget)\n",
                  policy.c_str(), tally.successes, tally.missions,
                  static_cast<double>(tally.steps) / tally.missions);
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s: %s\n", argv[0], error.what());
    return 1;
  }
  return 0;
}
