// EVALUATION code: what an evaluation campaign runs. A campaign is every combination of
// insertion task x initial grasp x depth noise x cloud noise x policy, where a policy is a
// tree file under a name. Each mission has its own seed, derived from what it is (task, grasp,
// policy, noise) and the campaign's seed, so a mission gives the same result whichever worker,
// shard or rerun runs it.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "tactex/evaluation/simulated_mission.hpp"
#include "tactex/robot/insertion_tolerance.hpp"

namespace tactex::evaluation {

// Which rule ends exploration: the shipped trees' belief (deployable), or the paper's oracle
// stop (TrulyFits, registered only under kPaper; truly_fits.hpp).
enum class StoppingProtocol { kDeployable, kPaper };

[[nodiscard]] const char* toString(StoppingProtocol protocol);  // "deployable", "paper"
// Throws std::invalid_argument naming the text and the accepted names.
[[nodiscard]] StoppingProtocol parseStoppingProtocol(const std::string& text);

struct CampaignPolicy {
  std::string name;       // how the database and the report call it ("bo", "random")
  std::string tree_path;  // the tree that is this policy
};

// Where the insertion tasks come from: the canonical 15 (by index), or generated from seeds.
enum class TaskSource { kCanonical, kGenerated };

struct CampaignConfig {
  std::vector<CampaignPolicy> policies;
  TaskSource tasks = TaskSource::kCanonical;
  std::vector<std::uint64_t> objects;  // canonical indices 0..14, or generator seeds
  int grasps = 72;                     // K of the paper's 72 initial grasps, spread evenly
  SensingMode mode = SensingMode::kIdeal;
  std::vector<double> depth_noise{0.0};  // m, tactile pixel noise levels
  std::vector<double> cloud_noise{0.0};  // m, noise levels on the ideal mode's points
  double slip = 0.0;                     // share of the roll not transmitted
  StoppingProtocol protocol = StoppingProtocol::kDeployable;
  std::uint64_t seed = 1;  // every mission's seed derives from it
  // The trees' exploration budget: a failed mission counts this many steps in the report's
  // "failures count as the budget" statistics.
  int budget = 10;
  double mission_timeout = 600.0;  // s of wall time per mission before it is halted (0: none)
  double success_error = robot::kInsertionTolerance;  // m: a true error below this is a success
  // What runs the missions (`tactex campaign`: its version and the digest of its executable),
  // so that a resumed campaign, a shard or a merge made with another build is refused: the trees
  // can be the same while the code below them changed. Empty: not recorded.
  std::string program;

  // Throws std::invalid_argument naming the field and the value: no policy, a repeated or
  // malformed policy name, a missing tree file, no object, a canonical index above 14, a
  // repeated object, grasps outside 1..72, an empty or repeated noise list, a negative or
  // non-finite noise, a slip outside [0, 1), a budget below 1, a negative timeout.
  void validate() const;

  // The configuration as (field, value) texts, in a fixed order: what a campaign database
  // stores, and what a rerun, a shard or a merge must match. A tree enters by its name and
  // the digest of its content and includes (treeDigest), not its path, so shards that run from
  // different checkouts agree. Throws like validate().
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> fields() const;
};

struct CampaignMission {
  int index = 0;             // position in campaignMissions' list
  std::uint64_t object = 0;  // canonical index or generator seed (CampaignConfig::tasks)
  int grasp = 0;             // 0..71
  int policy = 0;            // index into CampaignConfig::policies
  double depth_noise = 0.0;
  double cloud_noise = 0.0;
  std::uint64_t seed = 0;  // below 2^63
};

// Every mission, ordered by object, grasp, depth noise, cloud noise, then policy (the paired
// missions of one grasp are neighbours; one object's missions are contiguous, so a worker
// needs few scorer models at a time). Validates the configuration first.
[[nodiscard]] std::vector<CampaignMission> campaignMissions(const CampaignConfig& config);

// The grasp indices of K grasps spread evenly over the 72: floor(k * 72 / K), k < K.
// Throws std::invalid_argument for K outside 1..72.
[[nodiscard]] std::vector<int> spreadGrasps(int count);

// The seed of one mission: a 63-bit hash of the campaign seed and of what the mission is.
[[nodiscard]] std::uint64_t missionSeed(std::uint64_t campaign_seed, TaskSource tasks,
                                        std::uint64_t object, int grasp, const std::string& policy,
                                        double depth_noise, double cloud_noise);

// --shard K/N: the missions whose index is K-1 modulo N (round robin, so every shard gets a
// like share of every object and policy).
struct Shard {
  int index = 1;  // K, 1-based
  int count = 1;  // N
  [[nodiscard]] bool holds(const CampaignMission& mission) const {
    return mission.index % count == index - 1;
  }
  [[nodiscard]] std::string text() const;  // "K/N"
};

// Throws std::invalid_argument naming the text unless it is "K/N" with 1 <= K <= N.
[[nodiscard]] Shard parseShard(const std::string& text);

// A 16-hex-digit digest of a tree file and, recursively, of the files its <include path=...>
// elements name (relative to the including file). Throws std::runtime_error naming a file
// that cannot be read.
[[nodiscard]] std::string treeDigest(const std::string& path);

// A 16-hex-digit digest of a file's bytes (an executable, for CampaignConfig::program). Throws
// std::runtime_error naming a file that cannot be read.
[[nodiscard]] std::string fileDigest(const std::string& path);

// "0-3,7,9-10" for {0,1,2,3,7,9,10}; parseIndexList reads it back (any order, no repeats).
// parseIndexList throws std::invalid_argument naming the text.
[[nodiscard]] std::string formatIndexList(const std::vector<std::uint64_t>& values);
[[nodiscard]] std::vector<std::uint64_t> parseIndexList(const std::string& text);

// Shortest text that reads back to the same double, and a comma-separated list of them.
[[nodiscard]] std::string formatNumber(double value);
[[nodiscard]] std::string formatNumberList(const std::vector<double>& values);
// Throws std::invalid_argument naming `what` and the text for an item that is not a number.
[[nodiscard]] std::vector<double> parseNumberList(const std::string& text, const std::string& what);

}  // namespace tactex::evaluation
