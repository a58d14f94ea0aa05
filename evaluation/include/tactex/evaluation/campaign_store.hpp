// EVALUATION code: a campaign's results in one SQLite database, DIR/campaign.sqlite.
//
//   configuration(field, value)      CampaignConfig::fields(): what every writer must match
//   missions(mission, object, grasp, policy, depth_noise, cloud_noise, seed, steps,
//            step1_success, success, insertion_error, chosen_error, wall_seconds, outcome,
//            detail, tree_status, failure_stage, stopping_rule, stops, stopped_at_step,
//            truth_agreed_at_stop, best_fit_probability, simulated_seconds,
//            stage_wall_seconds, lost_in, diagnosis)
//   exploration_steps(mission, step, points, best_orientation, best_fit_probability,
//            best_true_error, chosen_orientation, chosen_policy, chosen_mean, chosen_stddev,
//            chosen_acquisition, wall_seconds)
//   runs(started, shard, jobs, host)  who wrote into it (informational)
//
// A mission's rows go in in one transaction, so the database holds each mission whole or not at
// all, whenever the writing process dies; a rerun skips the missions it holds. The missions'
// primary key is their index in the campaign's list, so no mission is counted twice.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tactex/evaluation/campaign.hpp"

namespace tactex::evaluation {

// A configuration that differs from the database's, or databases that do not go together.
class CampaignMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using CampaignFields = std::vector<std::pair<std::string, std::string>>;

struct StepRecord {
  int step = 0;
  int points = 0;
  int best_orientation = -1;
  double best_fit_probability = 0.0;
  double best_true_error = -1.0;  // m, the truth of the best orientation at this step
  int chosen_orientation = -1;    // the acquisition's choice; -1 when none was made
  std::string chosen_policy;
  double chosen_mean = 0.0;
  double chosen_stddev = 0.0;
  double chosen_acquisition = 0.0;
  double wall_seconds = 0.0;  // since the mission started
};

// Outcomes: "success", "failure" (the tree ran to its end; the truth says not inserted),
// "timeout" (halted at the mission timeout), "error" (an exception; `detail` holds it).
struct MissionRecord {
  CampaignMission mission;
  std::string policy;  // the policy's name
  int steps = 0;
  bool step1_success = false;  // succeeded after the first exploration step
  bool success = false;
  double insertion_error = -1.0;  // m, the truth of the orientation the object ended in; < 0: none
  double chosen_error = -1.0;     // m, the truth of the belief's best orientation; < 0: none
  double wall_seconds = 0.0;
  std::string outcome;
  std::string detail;
  std::string tree_status;
  std::string failure_stage;
  std::string stopping_rule;                 // "deployable" or "paper"
  int stops = 0;                             // times the stopping condition said stop
  std::optional<int> stopped_at_step;        // the step of the last stop
  std::optional<bool> truth_agreed_at_stop;  // the best orientation truly fit at the last stop
  double best_fit_probability = 0.0;
  double simulated_seconds = 0.0;
  // Wall seconds per stage of the mission (grasp, exploration, belief, scoring, reorientation,
  // insertion, other); stored as "stage=seconds;..." text.
  std::map<std::string, double> stage_wall_seconds;
  // Where a failed mission was lost and why, from the truth (evaluation::diagnoseMission);
  // empty for a success or a mission that threw.
  std::string lost_in;
  std::string diagnosis;
  std::vector<StepRecord> step_records;
};

class CampaignStore {
 public:
  // The database file of an output folder.
  [[nodiscard]] static std::filesystem::path databasePath(const std::filesystem::path& dir);

  // Opens DIR/campaign.sqlite for writing, creating the folder and the database with `fields`.
  // An existing database must hold exactly `fields`: otherwise CampaignMismatch names the first
  // field that differs with both values.
  static CampaignStore create(const std::filesystem::path& dir, const CampaignFields& fields);
  // Opens an existing database (report, merge). Throws std::runtime_error naming the path when
  // there is none or it is not a campaign database.
  static CampaignStore open(const std::filesystem::path& dir);

  CampaignStore(CampaignStore&&) noexcept;
  CampaignStore& operator=(CampaignStore&&) noexcept;
  ~CampaignStore();

  [[nodiscard]] const std::filesystem::path& path() const;
  [[nodiscard]] CampaignFields fields() const;
  [[nodiscard]] std::set<int> recordedMissions() const;
  [[nodiscard]] std::vector<MissionRecord> missions() const;  // by mission index, with steps
  // Every (started, shard, jobs, host) row of the runs table, oldest first.
  [[nodiscard]] std::vector<std::vector<std::string>> runs() const;

  // Writes the mission's rows in one transaction. Thread-safe. Throws std::runtime_error with
  // SQLite's message, and CampaignMismatch when the mission is already recorded.
  void record(const MissionRecord& record);
  void noteRun(const std::string& shard, int jobs);

 private:
  struct Impl;
  explicit CampaignStore(std::unique_ptr<Impl> impl);
  friend int mergeCampaigns(const std::filesystem::path& out,
                            const std::vector<std::filesystem::path>& inputs);
  std::unique_ptr<Impl> impl_;
};

// Writes OUT/campaign.sqlite with every mission of the input folders. Refuses, with
// CampaignMismatch naming the folders and what differs, inputs whose configurations differ and
// a mission found in two of them (by index, also against what OUT already holds). Writes
// nothing unless every check passes. Returns the number of missions copied.
int mergeCampaigns(const std::filesystem::path& out,
                   const std::vector<std::filesystem::path>& inputs);

}  // namespace tactex::evaluation
