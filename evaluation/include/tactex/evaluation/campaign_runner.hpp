// EVALUATION code: runs a campaign's missions on N worker processes into its database.
//
// Workers are processes, not threads: Ipopt's MUMPS (Debian's libdmumps_seq 5.5, under the
// belief's hyperparameter fit and the reorientation planner) keeps solver state in Fortran
// module variables and aborts when two threads factorize at once, and OMPL seeds every
// planner from one process-wide generator, so threads would neither survive nor repeat. A
// worker takes the next mission from a counter the workers share, prepares each object's task
// and scorer model once (the model is immutable; every mission's ScoreOrientations node scores
// through its own FitScorer over it) and records each mission in its own transaction.
//
// Whatever happens inside a mission is that mission's recorded outcome and the campaign goes
// on: an exception, a failed solver, a timeout, and also a worker that dies (a solver's abort,
// a crash, a kill), whose mission the coordinator records as an error before it starts a new
// worker. Missions already in the database are skipped, so rerunning a killed campaign
// continues where it stopped; workers die with their coordinator (PR_SET_PDEATHSIG).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "tactex/estimation/scoring/fit_scorer_model.hpp"
#include "tactex/evaluation/campaign.hpp"
#include "tactex/evaluation/campaign_store.hpp"
#include "tactex/sim/canonical_objects.hpp"

namespace tactex::evaluation {

struct CampaignProgress {
  int total = 0;        // missions of this shard
  int done = 0;         // of which recorded, in earlier runs and this one
  int done_before = 0;  // recorded when this run started
  int failures = 0;     // missions of this run that did not succeed
  int errors = 0;       // of which exceptions and timeouts
  double elapsed_seconds = 0.0;
  double missions_per_second = 0.0;  // this run's
  double seconds_left = -1.0;        // estimate; < 0 until a mission has finished
  std::string last;                  // one line on the mission just recorded
};

struct CampaignRunOptions {
  int jobs = 1;  // worker processes
  Shard shard;
  // Called in the calling process after every recorded mission.
  std::function<void(const CampaignProgress&)> progress;
  // Take no new mission once this many were recorded in this run (0: run them all): a
  // campaign interrupted at a mission boundary, for tests.
  int max_missions = 0;
};

struct CampaignRunSummary {
  int planned = 0;           // missions of this shard
  int already_recorded = 0;  // skipped, found in the database
  int ran = 0;
  int failures = 0;
  int errors = 0;
  double wall_seconds = 0.0;
};

// Checks the trees (checkCampaignTrees), opens or creates DIR/campaign.sqlite
// (CampaignStore::create), notes the run and runs every mission of the shard that the database
// does not hold. Applies the linear algebra thread policy (linear_algebra_threads.hpp) before
// the workers start. Throws std::invalid_argument for a bad configuration or jobs below 1 and
// CampaignMismatch for a database of another configuration, before any mission runs;
// std::runtime_error when a worker cannot write the database (the other workers are stopped).
// Call it from a process without other threads (it forks).
CampaignRunSummary runCampaign(const CampaignConfig& config, const std::filesystem::path& dir,
                               const CampaignRunOptions& options = {});

// Loads every policy's tree against the mission nodes without running it (under the paper
// protocol with TrulyFits declared too). Throws std::invalid_argument naming the policy: a
// tree that does not load (with the loader's file and line), or under the paper protocol a
// tree without a TrulyFits node.
void checkCampaignTrees(const CampaignConfig& config);

// Runs one mission and records what happened, never throwing for what happens inside it.
[[nodiscard]] MissionRecord runCampaignMission(
    const CampaignConfig& config, const CampaignMission& mission, const sim::InsertionTask& task,
    std::shared_ptr<const estimation::FitScorerModel> scorer);

// The insertion task of a campaign's object: canonicalTask or generateTask.
[[nodiscard]] sim::InsertionTask campaignTask(TaskSource tasks, std::uint64_t object);

}  // namespace tactex::evaluation
