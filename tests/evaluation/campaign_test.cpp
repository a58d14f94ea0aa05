// Campaigns: the mission list and its seeds, shards, the database (configuration checks,
// transactional records, merges), the workers (failures are outcomes), the paper protocol's
// stop, and a small real campaign (2 objects x 2 grasps x 2 policies, ideal sensing, test trees
// with a budget of 2 and no insertion) that gives the same database interrupted and resumed,
// sharded and merged, as in one run. The SIGKILL test is tests/apps/campaign_command_test.sh.
#include "tactex/evaluation/campaign.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "tactex/evaluation/campaign_runner.hpp"
#include "tactex/evaluation/campaign_store.hpp"
#include "tactex/evaluation/truly_fits.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/nodes/register_insertion_nodes.hpp"

namespace tactex::evaluation {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = TACTEX_SOURCE_DIR;
const fs::path kTestTrees = kSource / "tests/evaluation/campaign_trees";

// A fresh folder under the system's temporary one, removed when the test ends.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("tactex_campaign_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  [[nodiscard]] const fs::path& path() const { return path_; }
  [[nodiscard]] fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

CampaignConfig smallConfig() {
  CampaignConfig config;
  config.policies = {{"bo", (kTestTrees / "short_ucb.xml").string()},
                     {"random", (kTestTrees / "short_random.xml").string()}};
  config.objects = {0, 1};
  config.grasps = 2;
  config.mode = SensingMode::kIdeal;
  config.budget = 2;
  config.mission_timeout = 120.0;
  return config;
}

// Everything a database holds but the wall times, one line per row, missions then steps.
std::vector<std::string> contents(const fs::path& dir) {
  std::vector<std::string> lines;
  for (const MissionRecord& r : CampaignStore::open(dir).missions()) {
    std::ostringstream line;
    line.precision(17);
    line << r.mission.index << ' ' << r.mission.object << ' ' << r.mission.grasp << ' ' << r.policy
         << ' ' << r.mission.depth_noise << ' ' << r.mission.cloud_noise << ' ' << r.mission.seed
         << ' ' << r.steps << ' ' << r.step1_success << ' ' << r.success << ' ' << r.insertion_error
         << ' ' << r.chosen_error << ' ' << r.outcome << ' ' << r.detail << ' ' << r.tree_status
         << ' ' << r.failure_stage << ' ' << r.stopping_rule << ' ' << r.stops << ' '
         << r.stopped_at_step.value_or(-1) << ' '
         << (r.truth_agreed_at_stop ? int(*r.truth_agreed_at_stop) : -1) << ' '
         << r.best_fit_probability << ' ' << r.simulated_seconds;
    lines.push_back(line.str());
    for (const StepRecord& s : r.step_records) {
      std::ostringstream step;
      step.precision(17);
      step << "  step " << s.step << ' ' << s.points << ' ' << s.best_orientation << ' '
           << s.best_fit_probability << ' ' << s.best_true_error << ' ' << s.chosen_orientation
           << ' ' << s.chosen_policy << ' ' << s.chosen_mean << ' ' << s.chosen_stddev << ' '
           << s.chosen_acquisition;
      lines.push_back(step.str());
    }
  }
  return lines;
}

MissionRecord syntheticRecord(const CampaignMission& mission, const std::string& policy) {
  MissionRecord record;
  record.mission = mission;
  record.policy = policy;
  record.steps = 1 + mission.index % 3;
  record.success = mission.index % 2 == 0;
  record.step1_success = record.success && record.steps == 1;
  record.insertion_error = 0.001 * mission.index;
  record.outcome = record.success ? "success" : "failure";
  record.stopping_rule = "deployable";
  StepRecord step;
  step.step = 1;
  step.best_orientation = mission.index;
  record.step_records = {step};
  return record;
}

// ---- the mission list ----------------------------------------------------------------------

TEST(CampaignMissions, AreEveryCombinationInOrderWithPoliciesInnermost) {
  CampaignConfig config = smallConfig();
  config.depth_noise = {0.0, 0.002};
  const std::vector<CampaignMission> missions = campaignMissions(config);
  ASSERT_EQ(missions.size(), 2U * 2U * 2U * 2U);
  std::set<std::tuple<std::uint64_t, int, double, int>> combinations;
  for (std::size_t i = 0; i < missions.size(); ++i) {
    const CampaignMission& m = missions[i];
    EXPECT_EQ(m.index, static_cast<int>(i));
    EXPECT_EQ(m.policy, static_cast<int>(i % 2));
    combinations.emplace(m.object, m.grasp, m.depth_noise, m.policy);
  }
  EXPECT_EQ(combinations.size(), missions.size());
  EXPECT_EQ(missions.front().object, 0U);
  EXPECT_EQ(missions.back().object, 1U);
  EXPECT_EQ(missions[4].grasp, 36);  // two grasps spread over the 72: 0 and 36
}

TEST(CampaignMissions, SeedsDependOnWhatTheMissionIsNotOnTheRestOfTheCampaign) {
  const CampaignConfig config = smallConfig();
  CampaignConfig larger = config;
  larger.objects = {0, 1, 2};
  larger.depth_noise = {0.0, 0.004};
  std::map<std::tuple<std::uint64_t, int, int, double>, std::uint64_t> seeds;
  std::set<std::uint64_t> distinct;
  for (const CampaignMission& m : campaignMissions(config)) {
    seeds[{m.object, m.grasp, m.policy, m.depth_noise}] = m.seed;
    distinct.insert(m.seed);
    EXPECT_LT(m.seed, 1ULL << 63);
  }
  EXPECT_EQ(distinct.size(), seeds.size());
  int shared = 0;
  for (const CampaignMission& m : campaignMissions(larger)) {
    const auto it = seeds.find({m.object, m.grasp, m.policy, m.depth_noise});
    if (it == seeds.end()) continue;
    EXPECT_EQ(it->second, m.seed);
    ++shared;
  }
  EXPECT_EQ(shared, static_cast<int>(seeds.size()));
  CampaignConfig reseeded = config;
  reseeded.seed = 2;
  for (const CampaignMission& m : campaignMissions(reseeded)) {
    EXPECT_NE(seeds.at({m.object, m.grasp, m.policy, m.depth_noise}), m.seed);
  }
}

TEST(CampaignMissions, ShardsSplitTheListIntoDisjointLikeParts) {
  CampaignConfig config = smallConfig();
  config.grasps = 5;
  const std::vector<CampaignMission> missions = campaignMissions(config);  // 20
  std::vector<int> owners(missions.size(), 0);
  for (int k = 1; k <= 3; ++k) {
    const Shard shard = parseShard(std::to_string(k) + "/3");
    int held = 0;
    for (const CampaignMission& m : missions) {
      if (!shard.holds(m)) continue;
      ++owners[static_cast<std::size_t>(m.index)];
      ++held;
    }
    EXPECT_GE(held, 6);
    EXPECT_LE(held, 7);
  }
  EXPECT_TRUE(std::all_of(owners.begin(), owners.end(), [](int n) { return n == 1; }));
  for (const std::string bad : {"0/3", "4/3", "3", "1/0", "a/b", "1/2/3", "-1/2"}) {
    EXPECT_THROW((void)parseShard(bad), std::invalid_argument) << bad;
  }
}

TEST(CampaignMissions, ListsReadBackAndBadOnesAreNamed) {
  EXPECT_EQ(parseIndexList("0-3,7,9-10"), (std::vector<std::uint64_t>{0, 1, 2, 3, 7, 9, 10}));
  EXPECT_EQ(formatIndexList({9, 0, 1, 2, 3, 7, 10}), "0-3,7,9-10");
  EXPECT_THROW((void)parseIndexList("3-1"), std::invalid_argument);
  EXPECT_THROW((void)parseIndexList("1,1"), std::invalid_argument);
  EXPECT_THROW((void)parseIndexList("1,x"), std::invalid_argument);
  EXPECT_EQ(parseNumberList("0,0.002,1e-3", "noise"), (std::vector<double>{0.0, 0.002, 0.001}));
  EXPECT_EQ(formatNumberList({0.0, 0.002, 0.1 + 0.2}), "0,0.002,0.30000000000000004");
  try {
    (void)parseNumberList("0,2mm", "--noise-depth");
    FAIL() << "accepted 2mm";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("'2mm'"), std::string::npos) << error.what();
  }
}

TEST(CampaignMissions, BadConfigurationsAreRefusedNamingTheField) {
  const auto refusal = [](CampaignConfig config) {
    try {
      config.validate();
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  CampaignConfig config = smallConfig();
  config.objects = {3, 15};
  EXPECT_NE(refusal(config).find("object 15"), std::string::npos) << refusal(config);
  config = smallConfig();
  config.policies[1].name = "bo";
  EXPECT_NE(refusal(config).find("named twice"), std::string::npos) << refusal(config);
  config = smallConfig();
  config.policies[1].tree_path = "/no/such/tree.xml";
  EXPECT_NE(refusal(config).find("/no/such/tree.xml"), std::string::npos) << refusal(config);
  config = smallConfig();
  config.grasps = 73;
  EXPECT_NE(refusal(config).find("grasps = 73"), std::string::npos) << refusal(config);
  config = smallConfig();
  config.cloud_noise = {0.001, -0.001};
  EXPECT_NE(refusal(config).find("cloud noise"), std::string::npos) << refusal(config);
  config = smallConfig();
  config.tasks = TaskSource::kGenerated;
  config.objects = {1000, 1001};  // generator seeds: any number
  EXPECT_EQ(refusal(config), "accepted");
}

TEST(CampaignMissions, ATreeEntersTheConfigurationByItsContentAndIncludes) {
  TempDir dir;
  fs::create_directories(dir / "subtrees");
  std::ofstream(dir / "main.xml") << "<root BTCPP_format=\"4\"><include path=\"subtrees/s.xml\"/>"
                                  << "</root>";
  std::ofstream(dir / "subtrees/s.xml") << "<root BTCPP_format=\"4\"/>";
  const std::string before = treeDigest((dir / "main.xml").string());
  EXPECT_EQ(before.size(), 16U);
  fs::create_directories(dir / "elsewhere/subtrees");
  fs::copy(dir / "main.xml", dir / "elsewhere/main.xml");
  fs::copy(dir / "subtrees/s.xml", dir / "elsewhere/subtrees/s.xml");
  EXPECT_EQ(treeDigest((dir / "elsewhere/main.xml").string()), before);  // paths do not count
  std::ofstream(dir / "subtrees/s.xml") << "<root BTCPP_format=\"4\"><!-- changed --></root>";
  EXPECT_NE(treeDigest((dir / "main.xml").string()), before);
  EXPECT_THROW((void)treeDigest((dir / "none.xml").string()), std::runtime_error);
}

TEST(CampaignMissions, AFileDigestChangesWithOneByteAndNamesAFileItCannotRead) {
  TempDir dir;
  std::ofstream(dir / "program", std::ios::binary) << std::string(
      "\x7f"
      "ELF\0\1",
      6);
  const std::string before = fileDigest((dir / "program").string());
  EXPECT_EQ(before.size(), 16U);
  EXPECT_EQ(fileDigest((dir / "program").string()), before);
  std::ofstream(dir / "program", std::ios::binary) << std::string(
      "\x7f"
      "ELF\0\2",
      6);
  EXPECT_NE(fileDigest((dir / "program").string()), before);
  try {
    (void)fileDigest((dir / "none").string());
    FAIL() << "read a file that does not exist";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("none"), std::string::npos) << error.what();
  }
}

// ---- the database --------------------------------------------------------------------------

TEST(CampaignStore, ADifferentConfigurationIsRefusedNamingTheField) {
  TempDir dir;
  const CampaignConfig config = smallConfig();
  { CampaignStore store = CampaignStore::create(dir.path(), config.fields()); }
  EXPECT_NO_THROW({ CampaignStore again = CampaignStore::create(dir.path(), config.fields()); });
  CampaignConfig kinematic = config;
  kinematic.mode = SensingMode::kKinematic;
  try {
    CampaignStore store = CampaignStore::create(dir.path(), kinematic.fields());
    FAIL() << "accepted another simulation mode";
  } catch (const CampaignMismatch& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("'sim'"), std::string::npos) << what;
    EXPECT_NE(what.find("'ideal'"), std::string::npos) << what;
    EXPECT_NE(what.find("'kinematic'"), std::string::npos) << what;
  }
  CampaignConfig other_program = config;
  other_program.program = "tactex 0123456789abcdef";
  try {
    CampaignStore store = CampaignStore::create(dir.path(), other_program.fields());
    FAIL() << "accepted the missions of another program";
  } catch (const CampaignMismatch& error) {
    EXPECT_NE(std::string(error.what()).find("'program'"), std::string::npos) << error.what();
  }
  CampaignConfig other_tree = config;
  other_tree.policies[1].tree_path = (kTestTrees / "short_ucb.xml").string();
  try {
    CampaignStore store = CampaignStore::create(dir.path(), other_tree.fields());
    FAIL() << "accepted another tree for policy random";
  } catch (const CampaignMismatch& error) {
    EXPECT_NE(std::string(error.what()).find("'tree random'"), std::string::npos) << error.what();
  }
}

TEST(CampaignStore, RecordsReadBackWholeAndAMissionOnlyOnce) {
  TempDir dir;
  const CampaignConfig config = smallConfig();
  const std::vector<CampaignMission> missions = campaignMissions(config);
  CampaignStore store = CampaignStore::create(dir.path(), config.fields());
  MissionRecord record = syntheticRecord(missions[3], "random");
  record.truth_agreed_at_stop = false;
  record.stopped_at_step = 2;
  record.chosen_error = -1.0;  // none
  record.stage_wall_seconds = {{"belief", 0.25}, {"insertion", 1.5}};
  record.lost_in = "belief";
  record.diagnosis = "the best orientation truly errs 4.2 mm";
  StepRecord second;
  second.step = 2;
  second.chosen_orientation = 17;
  second.chosen_policy = "random";
  second.best_true_error = 0.0042;
  record.step_records.push_back(second);
  store.record(record);
  EXPECT_THROW(store.record(record), CampaignMismatch);
  const std::vector<MissionRecord> back = CampaignStore::open(dir.path()).missions();
  ASSERT_EQ(back.size(), 1U);
  EXPECT_EQ(back[0].mission.index, 3);
  EXPECT_EQ(back[0].mission.seed, missions[3].seed);
  EXPECT_EQ(back[0].policy, "random");
  EXPECT_DOUBLE_EQ(back[0].insertion_error, 0.003);
  EXPECT_LT(back[0].chosen_error, 0.0);
  EXPECT_EQ(back[0].truth_agreed_at_stop, std::optional<bool>(false));
  EXPECT_EQ(back[0].stopped_at_step, std::optional<int>(2));
  EXPECT_EQ(back[0].stage_wall_seconds, record.stage_wall_seconds);
  EXPECT_EQ(back[0].lost_in, "belief");
  EXPECT_EQ(back[0].diagnosis, record.diagnosis);
  ASSERT_EQ(back[0].step_records.size(), 2U);
  EXPECT_EQ(back[0].step_records[0].chosen_orientation, -1);
  EXPECT_EQ(back[0].step_records[1].chosen_orientation, 17);
  EXPECT_DOUBLE_EQ(back[0].step_records[1].best_true_error, 0.0042);
  EXPECT_EQ(store.recordedMissions(), (std::set<int>{3}));
}

TEST(CampaignStore, MergeRefusesMismatchedConfigurationsAndDuplicates) {
  TempDir dir;
  const CampaignConfig config = smallConfig();
  const std::vector<CampaignMission> missions = campaignMissions(config);
  {
    CampaignStore a = CampaignStore::create(dir / "a", config.fields());
    CampaignStore b = CampaignStore::create(dir / "b", config.fields());
    a.record(syntheticRecord(missions[0], "bo"));
    b.record(syntheticRecord(missions[1], "random"));
    b.record(syntheticRecord(missions[2], "bo"));
    CampaignConfig noisy = config;
    noisy.cloud_noise = {0.001};
    CampaignStore c = CampaignStore::create(dir / "c", noisy.fields());
    c.record(syntheticRecord(missions[3], "random"));
    CampaignStore d = CampaignStore::create(dir / "d", config.fields());
    d.record(syntheticRecord(missions[2], "bo"));
  }
  try {
    (void)mergeCampaigns(dir / "out", {dir / "a", dir / "c"});
    FAIL() << "merged two configurations";
  } catch (const CampaignMismatch& error) {
    EXPECT_NE(std::string(error.what()).find("'noise_cloud'"), std::string::npos) << error.what();
  }
  EXPECT_FALSE(fs::exists(CampaignStore::databasePath(dir / "out")));
  try {
    (void)mergeCampaigns(dir / "out", {dir / "a", dir / "b", dir / "d"});
    FAIL() << "merged a mission twice";
  } catch (const CampaignMismatch& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("mission 2 "), std::string::npos) << what;
    EXPECT_NE(what.find((dir / "b").string()), std::string::npos) << what;
    EXPECT_NE(what.find((dir / "d").string()), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(CampaignStore::databasePath(dir / "out")));
  EXPECT_EQ(mergeCampaigns(dir / "out", {dir / "a", dir / "b"}), 3);
  EXPECT_EQ(CampaignStore::open(dir / "out").recordedMissions(), (std::set<int>{0, 1, 2}));
  EXPECT_THROW((void)mergeCampaigns(dir / "out", {dir / "d"}), CampaignMismatch);  // 2 is there
}

// ---- trees, protocols and outcomes ---------------------------------------------------------

TEST(CampaignTrees, EachProtocolRefusesTheOtherOnesTrees) {
  CampaignConfig shipped = smallConfig();
  shipped.policies = {{"bo", (kSource / "trees/insert_unknown_object.xml").string()}};
  EXPECT_NO_THROW(checkCampaignTrees(shipped));
  shipped.protocol = StoppingProtocol::kPaper;
  try {
    checkCampaignTrees(shipped);
    FAIL() << "ran a belief-stopping tree under the paper protocol";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("no TrulyFits"), std::string::npos) << error.what();
  }
  CampaignConfig paper = smallConfig();
  paper.policies = {{"bo", (kSource / "trees/paper_protocol/insert_unknown_object.xml").string()},
                    {"random", (kSource / "trees/paper_protocol/random.xml").string()},
                    {"exploit", (kSource / "trees/paper_protocol/exploit_only.xml").string()},
                    {"explore", (kSource / "trees/paper_protocol/explore_only.xml").string()}};
  paper.protocol = StoppingProtocol::kPaper;
  EXPECT_NO_THROW(checkCampaignTrees(paper));
  paper.protocol = StoppingProtocol::kDeployable;
  try {
    checkCampaignTrees(paper);
    FAIL() << "loaded TrulyFits outside the paper protocol";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("--protocol paper"), std::string::npos)
        << error.what();
  }
}

TEST(CampaignTrees, TrulyFitsIsNotAnInsertionNode) {
  nodes::MissionContext context;
  bt::Factory factory;
  nodes::registerInsertionNodes(factory, context);
  for (const std::string& id : paperProtocolNodeIds()) {
    EXPECT_EQ(factory.manifests().count(id), 0U) << id;
  }
  declarePaperProtocolNodes(factory);
  EXPECT_EQ(factory.manifests().count("TrulyFits"), 1U);
}

TEST(CampaignRun, AnExceptionAndATimeoutAreOutcomesAndTheCampaignGoesOn) {
  TempDir dir;
  CampaignConfig config = smallConfig();
  config.policies = {{"throws", (kTestTrees / "throws.xml").string()},
                     {"sleeps", (kTestTrees / "sleeps.xml").string()}};
  config.objects = {0};
  config.grasps = 1;
  // Long enough for the throwing mission to reach its scoring pass on a loaded machine (it
  // took over 0.5 s beside the kinematic missions), far below the sleeping one's 20 s.
  config.mission_timeout = 5.0;
  const CampaignRunSummary summary = runCampaign(config, dir.path(), {});
  EXPECT_EQ(summary.ran, 2);
  EXPECT_EQ(summary.errors, 2);
  const std::vector<MissionRecord> records = CampaignStore::open(dir.path()).missions();
  ASSERT_EQ(records.size(), 2U);
  EXPECT_EQ(records[0].outcome, "error");
  EXPECT_NE(records[0].detail.find("'samples' = 1"), std::string::npos) << records[0].detail;
  EXPECT_EQ(records[0].steps, 1);
  EXPECT_EQ(records[1].outcome, "timeout");
  EXPECT_EQ(records[1].tree_status, "RUNNING");
  EXPECT_LT(records[1].wall_seconds, 15.0);
  EXPECT_FALSE(records[0].success || records[1].success);
}

TEST(CampaignRun, ThePaperProtocolStopsWhereTheTruthFits) {
  TempDir dir;
  CampaignConfig config = smallConfig();
  config.policies = {{"bo", (kTestTrees / "short_paper.xml").string()}};
  config.protocol = StoppingProtocol::kPaper;
  (void)runCampaign(config, dir.path(), {});
  const std::vector<MissionRecord> records = CampaignStore::open(dir.path()).missions();
  ASSERT_EQ(records.size(), 4U);
  for (const MissionRecord& r : records) {
    SCOPED_TRACE(r.detail);
    EXPECT_EQ(r.stopping_rule, "paper");
    ASSERT_EQ(static_cast<int>(r.step_records.size()), r.steps);
    for (const StepRecord& s : r.step_records) {
      ASSERT_GE(s.best_true_error, 0.0);
      const bool fits = s.best_true_error < config.success_error;
      // The tree stops at the first step that truly fits, and only there.
      EXPECT_EQ(fits, r.stopped_at_step == s.step) << "step " << s.step;
      if (fits) {
        EXPECT_EQ(s.step, r.steps);
      }
    }
    if (r.stopped_at_step) {
      EXPECT_EQ(r.truth_agreed_at_stop, std::optional<bool>(true));
    }
    EXPECT_EQ(r.stops, r.stopped_at_step ? 1 : 0);
    // A failure says where it was lost; a success is lost nowhere.
    EXPECT_EQ(r.lost_in.empty(), r.success) << r.diagnosis;
  }
}

TEST(CampaignRun, ResumedAndMergedRunsGiveTheDatabaseOfOneRun) {
  TempDir dir;
  const CampaignConfig config = smallConfig();
  {
    CampaignRunOptions options;
    options.jobs = 2;
    const CampaignRunSummary summary = runCampaign(config, dir / "whole", options);
    EXPECT_EQ(summary.planned, 8);
    EXPECT_EQ(summary.ran, 8);
  }
  const std::vector<std::string> expected = contents(dir / "whole");
  ASSERT_EQ(std::count_if(expected.begin(), expected.end(),
                          [](const std::string& line) { return line[0] != ' '; }),
            8);
  {
    // Interrupted after 3 missions, then the same command again.
    CampaignRunOptions interrupted;
    interrupted.max_missions = 3;
    EXPECT_EQ(runCampaign(config, dir / "resumed", interrupted).ran, 3);
    CampaignRunOptions rest;
    rest.jobs = 2;
    const CampaignRunSummary summary = runCampaign(config, dir / "resumed", rest);
    EXPECT_EQ(summary.already_recorded, 3);
    EXPECT_EQ(summary.ran, 5);
  }
  EXPECT_EQ(contents(dir / "resumed"), expected);
  for (int k = 1; k <= 2; ++k) {
    CampaignRunOptions options;
    options.shard = parseShard(std::to_string(k) + "/2");
    EXPECT_EQ(runCampaign(config, dir / ("shard" + std::to_string(k)), options).ran, 4);
  }
  EXPECT_EQ(mergeCampaigns(dir / "merged", {dir / "shard1", dir / "shard2"}), 8);
  EXPECT_EQ(contents(dir / "merged"), expected);
}

}  // namespace
}  // namespace tactex::evaluation
