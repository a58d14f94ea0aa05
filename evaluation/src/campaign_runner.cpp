// EVALUATION code: the campaign's workers (see the header).
#include "tactex/evaluation/campaign_runner.hpp"

#include <poll.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <new>
#include <set>
#include <sstream>
#include <vector>

#include "tactex/estimation/linear_algebra_threads.hpp"
#include "tactex/evaluation/mission_diagnosis.hpp"
#include "tactex/evaluation/paper_mode_mission.hpp"
#include "tactex/evaluation/truly_fits.hpp"
#include "tactex/executive/errors.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/nodes/register_insertion_nodes.hpp"

namespace tactex::evaluation {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The condition nodes whose SUCCESS ends exploration in the shipped and paper trees.
bool isStoppingCondition(const std::string& id) {
  return id == "FitLikely" || id == "TrulyFits";
}

// Collects one row per exploration step, the truth of each step's best orientation, and the
// stops the tree's stopping condition made.
class StepCollector final : public nodes::MissionListener {
 public:
  StepCollector(double success_error, Clock::time_point started)
      : success_error_(success_error), started_(started) {}

  void setTruth(const MissionTruth* truth) { truth_ = truth; }

  void explored(int step, const robot::SensedSection& /*section*/) override {
    StepRecord row;
    row.step = step;
    rows_.push_back(row);
  }
  void beliefUpdated(int /*step*/, const estimation::ShapeBelief& belief) override {
    if (rows_.empty()) return;
    rows_.back().points = belief.pointCount();
    centre_ = belief.centre();
  }
  void scored(int /*step*/, const estimation::OrientationScores& scores, int best) override {
    if (rows_.empty()) return;
    StepRecord& row = rows_.back();
    row.best_orientation = best;
    row.best_fit_probability = scores.fit_probability[best];
    if (truth_ != nullptr) row.best_true_error = truth_->candidateError(best, centre_);
    row.wall_seconds = secondsSince(started_);
  }
  void selected(int /*step*/, const estimation::SectionChoice& choice) override {
    if (rows_.empty()) return;
    StepRecord& row = rows_.back();
    row.chosen_orientation = choice.orientation_index;
    row.chosen_policy = choice.policy;
    row.chosen_mean = choice.orientation_mean;
    row.chosen_stddev = choice.orientation_stddev;
    row.chosen_acquisition = choice.orientation_acquisition;
  }
  void transition(const bt::Transition& t) {
    if (t.current != bt::NodeStatus::kSuccess || !isStoppingCondition(t.node->registrationId()))
      return;
    ++stops_;
    if (rows_.empty()) return;
    stopped_at_step_ = rows_.back().step;
    const double error = rows_.back().best_true_error;
    truth_agreed_ = error >= 0.0 && error < success_error_;
  }

  void fill(MissionRecord& record) const {
    record.step_records = rows_;
    record.stops = stops_;
    record.stopped_at_step = stopped_at_step_;
    record.truth_agreed_at_stop = truth_agreed_;
  }

 private:
  double success_error_;
  Clock::time_point started_;
  const MissionTruth* truth_ = nullptr;
  std::optional<Eigen::Vector3d> centre_;
  std::vector<StepRecord> rows_;
  int stops_ = 0;
  std::optional<int> stopped_at_step_;
  std::optional<bool> truth_agreed_;
};

std::string describe(const CampaignConfig& config, const CampaignMission& mission) {
  std::ostringstream text;
  text << (config.tasks == TaskSource::kCanonical ? "object " : "task seed ") << mission.object
       << " grasp " << mission.grasp << " "
       << config.policies[static_cast<std::size_t>(mission.policy)].name;
  if (config.depth_noise.size() > 1 || mission.depth_noise > 0.0) {
    text << " depth noise " << mission.depth_noise * 1e3 << " mm";
  }
  if (config.cloud_noise.size() > 1 || mission.cloud_noise > 0.0) {
    text << " cloud noise " << mission.cloud_noise * 1e3 << " mm";
  }
  return text.str();
}

// The insertion task and scorer model of the object a worker is on. Workers take missions in
// list order, where each object's missions are contiguous, so a worker prepares an object once
// and holds one at a time.
class CurrentTask {
 public:
  explicit CurrentTask(TaskSource tasks) : tasks_(tasks) {}

  // Empty `error` when prepared; otherwise why the task could not be.
  struct Prepared {
    sim::InsertionTask task;
    std::shared_ptr<const estimation::FitScorerModel> model;
    std::string error;
  };

  const Prepared& of(std::uint64_t object) {
    if (held_ && object_ == object) return prepared_;
    prepared_ = Prepared();
    held_ = true;
    object_ = object;
    try {
      prepared_.task = campaignTask(tasks_, object);
      prepared_.model = paperModeScorerModel(prepared_.task);
    } catch (const std::exception& error) {
      prepared_.error = std::string("preparing the task: ") + error.what();
    }
    return prepared_;
  }

 private:
  TaskSource tasks_;
  bool held_ = false;
  std::uint64_t object_ = 0;
  Prepared prepared_;
};

// Why a mission that ran to its end failed, in numbers that do not depend on the machine (no
// wall time), so that reruns give the same text.
std::string failureDetail(const MissionOutcome& outcome, double success_error) {
  std::ostringstream text;
  text << "tree " << bt::toString(outcome.tree_status);
  if (outcome.tree_status == bt::NodeStatus::kSuccess && outcome.achieved_error >= 0.0) {
    text << "; the truth misses by " << outcome.achieved_error * 1e3
         << " mm (>= " << success_error * 1e3 << " mm)";
  }
  if (!outcome.failure_reason.empty()) {
    text << "; last failure in " << (outcome.failure_stage.empty() ? "?" : outcome.failure_stage)
         << " (" << outcome.failed_node << "): " << outcome.failure_reason;
  }
  return text.str();
}

MissionRecord errorRecord(const CampaignConfig& config, const CampaignMission& mission,
                          const std::string& what, double wall_seconds) {
  MissionRecord record;
  record.mission = mission;
  record.policy = config.policies[static_cast<std::size_t>(mission.policy)].name;
  record.outcome = "error";
  record.detail = what;
  record.stopping_rule = toString(config.protocol);
  record.wall_seconds = wall_seconds;
  return record;
}

// What a worker tells the coordinator about a recorded mission.
enum class WorkerOutcome : std::int32_t { kSuccess, kFailure, kTimeout, kError };

const char* toString(WorkerOutcome outcome) {
  switch (outcome) {
    case WorkerOutcome::kSuccess:
      return "success";
    case WorkerOutcome::kFailure:
      return "failure";
    case WorkerOutcome::kTimeout:
      return "timeout";
    case WorkerOutcome::kError:
      return "error";
  }
  return "error";
}

WorkerOutcome outcomeOf(const MissionRecord& record) {
  if (record.outcome == "success") return WorkerOutcome::kSuccess;
  if (record.outcome == "timeout") return WorkerOutcome::kTimeout;
  if (record.outcome == "error") return WorkerOutcome::kError;
  return WorkerOutcome::kFailure;
}

// One message on a worker's pipe; kFatal is followed by `length` bytes of text.
struct WorkerMessage {
  enum Kind : std::int32_t { kStarted = 1, kRecorded = 2, kFatal = 3 };
  std::int32_t kind = 0;
  std::int32_t position = 0;  // in the pending list
  WorkerOutcome outcome = WorkerOutcome::kError;
  std::int32_t steps = 0;
  std::int32_t length = 0;
};

struct WorkerEvent {
  enum Kind { kRecorded, kDied, kFatal };
  Kind kind = kRecorded;
  int position = 0;
  WorkerOutcome outcome = WorkerOutcome::kError;
  int steps = 0;
  std::string text;
};

// The counters the workers share, in memory mapped into every worker.
struct SharedCounters {
  std::atomic<std::size_t> next{0};  // the next pending mission to take
  std::atomic<int> taken{0};         // missions taken in this run
};

bool writeAll(int fd, const void* data, std::size_t size) {
  const char* bytes = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t written = ::write(fd, bytes, size);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) return false;
    bytes += written;
    size -= static_cast<std::size_t>(written);
  }
  return true;
}

// False at end of file (or an error) before `size` bytes.
bool readAll(int fd, void* data, std::size_t size) {
  char* bytes = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t got = ::read(fd, bytes, size);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    bytes += got;
    size -= static_cast<std::size_t>(got);
  }
  return true;
}

std::string describeExit(int status) {
  std::ostringstream text;
  text << "the worker process died during this mission: ";
  if (WIFSIGNALED(status)) {
    text << "signal " << WTERMSIG(status) << " (" << strsignal(WTERMSIG(status)) << ")";
  } else if (WIFEXITED(status)) {
    text << "exit code " << WEXITSTATUS(status);
  } else {
    text << "status " << status;
  }
  return text.str();
}

// The worker processes of one run and the coordinator's side of their pipes.
class WorkerPool {
 public:
  WorkerPool(const CampaignConfig& config, std::filesystem::path dir,
             const std::vector<CampaignMission>& pending, int max_missions)
      : config_(config), dir_(std::move(dir)), pending_(pending), max_missions_(max_missions) {
    void* memory = mmap(nullptr, sizeof(SharedCounters), PROT_READ | PROT_WRITE,
                        MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (memory == MAP_FAILED) {
      throw std::runtime_error(std::string("campaign: cannot map shared memory: ") +
                               std::strerror(errno));
    }
    shared_ = new (memory) SharedCounters();
  }
  ~WorkerPool() {
    stopAll();
    while (running())
      (void)wait();
    shared_->~SharedCounters();
    munmap(shared_, sizeof(SharedCounters));
  }
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  [[nodiscard]] bool running() const { return !workers_.empty(); }
  [[nodiscard]] bool workLeft() const {
    if (max_missions_ > 0 && shared_->taken.load() >= max_missions_) return false;
    return shared_->next.load() < pending_.size();
  }

  void spawn() {
    int fds[2];
    if (pipe(fds) != 0) {
      throw std::runtime_error(std::string("campaign: pipe: ") + std::strerror(errno));
    }
    const pid_t coordinator = getpid();
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid < 0) {
      close(fds[0]);
      close(fds[1]);
      throw std::runtime_error(std::string("campaign: fork: ") + std::strerror(errno));
    }
    if (pid == 0) {
      close(fds[0]);
      for (const Worker& other : workers_)
        close(other.fd);
      // A worker must not outlive its coordinator, or a rerun would race it for missions.
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (getppid() != coordinator) _exit(0);
      _exit(work(fds[1]));
    }
    close(fds[1]);
    workers_.push_back({pid, fds[0], -1});
  }

  void stopAll() {
    for (const Worker& worker : workers_)
      kill(worker.pid, SIGTERM);
  }

  // Blocks until at least one worker reports or ends; a worker that ends is reaped.
  std::vector<WorkerEvent> wait() {
    std::vector<pollfd> fds;
    for (const Worker& worker : workers_)
      fds.push_back({worker.fd, POLLIN, 0});
    while (poll(fds.data(), fds.size(), -1) < 0) {
      if (errno != EINTR)
        throw std::runtime_error(std::string("campaign: poll: ") + std::strerror(errno));
    }
    std::vector<WorkerEvent> events;
    std::vector<Worker> still;
    for (std::size_t i = 0; i < workers_.size(); ++i) {
      Worker& worker = workers_[i];
      if ((fds[i].revents & (POLLIN | POLLHUP | POLLERR)) == 0) {
        still.push_back(worker);
        continue;
      }
      WorkerMessage message;
      if (readAll(worker.fd, &message, sizeof message)) {
        if (message.kind == WorkerMessage::kStarted) {
          worker.in_flight = message.position;
        } else if (message.kind == WorkerMessage::kRecorded) {
          worker.in_flight = -1;
          events.push_back(
              {WorkerEvent::kRecorded, message.position, message.outcome, message.steps, {}});
        } else {
          std::string text(static_cast<std::size_t>(std::max(0, message.length)), '\0');
          (void)readAll(worker.fd, text.data(), text.size());
          events.push_back({WorkerEvent::kFatal, message.position, WorkerOutcome::kError, 0, text});
        }
        still.push_back(worker);
        continue;
      }
      // End of the pipe: the worker is gone.
      close(worker.fd);
      int status = 0;
      while (waitpid(worker.pid, &status, 0) < 0 && errno == EINTR) {
      }
      const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
      if (worker.in_flight >= 0 && !clean) {
        events.push_back(
            {WorkerEvent::kDied, worker.in_flight, WorkerOutcome::kError, 0, describeExit(status)});
      }
    }
    workers_ = std::move(still);
    return events;
  }

 private:
  struct Worker {
    pid_t pid;
    int fd;
    int in_flight;  // position of the mission it runs, -1 between missions
  };

  // A worker's life: take missions until none is left. Returns the exit code.
  int work(int fd) {
    try {
      signal(SIGPIPE, SIG_DFL);
      CampaignStore store = CampaignStore::open(dir_);
      CurrentTask current(config_.tasks);
      while (true) {
        if (max_missions_ > 0 && shared_->taken.fetch_add(1) >= max_missions_) break;
        const std::size_t i = shared_->next.fetch_add(1);
        if (i >= pending_.size()) break;
        const CampaignMission& mission = pending_[i];
        WorkerMessage started;
        started.kind = WorkerMessage::kStarted;
        started.position = static_cast<std::int32_t>(i);
        if (!writeAll(fd, &started, sizeof started)) return 1;
        const CurrentTask::Prepared& prepared = current.of(mission.object);
        const MissionRecord record =
            prepared.error.empty()
                ? runCampaignMission(config_, mission, prepared.task, prepared.model)
                : errorRecord(config_, mission, prepared.error, 0.0);
        store.record(record);
        WorkerMessage done;
        done.kind = WorkerMessage::kRecorded;
        done.position = started.position;
        done.outcome = outcomeOf(record);
        done.steps = record.steps;
        if (!writeAll(fd, &done, sizeof done)) return 1;
      }
      return 0;
    } catch (const std::exception& error) {
      const std::string text = error.what();
      WorkerMessage fatal;
      fatal.kind = WorkerMessage::kFatal;
      fatal.length = static_cast<std::int32_t>(text.size());
      (void)writeAll(fd, &fatal, sizeof fatal);
      (void)writeAll(fd, text.data(), text.size());
      return 2;
    }
  }

  const CampaignConfig& config_;
  std::filesystem::path dir_;
  const std::vector<CampaignMission>& pending_;
  int max_missions_;
  SharedCounters* shared_ = nullptr;
  std::vector<Worker> workers_;
};
}  // namespace

sim::InsertionTask campaignTask(TaskSource tasks, std::uint64_t object) {
  if (tasks == TaskSource::kCanonical) return sim::canonicalTask(static_cast<int>(object));
  return sim::generateTask(object);
}

void checkCampaignTrees(const CampaignConfig& config) {
  config.validate();
  static nodes::MissionContext declaration_only;
  for (const CampaignPolicy& policy : config.policies) {
    bt::Factory factory;
    nodes::registerInsertionNodes(factory, declaration_only);
    if (config.protocol == StoppingProtocol::kPaper) declarePaperProtocolNodes(factory);
    bool has_paper_stop = false;
    try {
      const bt::Tree tree = factory.createTreeFromFile(policy.tree_path);
      tree.visitNodes([&](bt::TreeNode& node) {
        if (node.registrationId() == "TrulyFits") has_paper_stop = true;
      });
    } catch (const bt::Error& error) {
      std::string hint;
      if (config.protocol == StoppingProtocol::kDeployable &&
          std::string(error.what()).find("TrulyFits") != std::string::npos) {
        hint = " (TrulyFits is the paper protocol's stop: --protocol paper)";
      }
      throw std::invalid_argument("policy " + policy.name + ": " + error.what() + hint);
    }
    if (config.protocol == StoppingProtocol::kPaper && !has_paper_stop) {
      throw std::invalid_argument(
          "policy " + policy.name + ": tree '" + policy.tree_path +
          "' has no TrulyFits node, so it would not stop by the paper's rule under --protocol "
          "paper (the paper-protocol trees are in trees/paper_protocol/)");
    }
  }
}

MissionRecord runCampaignMission(const CampaignConfig& config, const CampaignMission& mission,
                                 const sim::InsertionTask& task,
                                 std::shared_ptr<const estimation::FitScorerModel> scorer) {
  const auto started = Clock::now();
  const CampaignPolicy& policy = config.policies.at(static_cast<std::size_t>(mission.policy));
  auto collector = std::make_shared<StepCollector>(config.success_error, started);
  MissionRecord record = errorRecord(config, mission, "", 0.0);
  try {
    MissionSpec spec;
    spec.tree_path = policy.tree_path;
    spec.task = task;
    spec.grasp = mission.grasp;
    spec.seed = mission.seed;
    spec.mode = config.mode;
    spec.depth_noise = mission.depth_noise;
    spec.cloud_noise = mission.cloud_noise;
    spec.slip = config.slip;
    spec.success_error = config.success_error;
    spec.max_wall_seconds = config.mission_timeout;
    spec.scorer = std::move(scorer);
    const bool paper = config.protocol == StoppingProtocol::kPaper;
    spec.prepare = [collector, paper](bt::Factory& factory, const MissionTruth& truth,
                                      nodes::MissionLog& log) {
      if (paper) registerPaperProtocolNodes(factory, truth, log);
      collector->setTruth(&truth);
      log.add(collector);
    };
    spec.attach_to_tree = [collector](bt::Tree& tree) -> std::shared_ptr<void> {
      tree.context().addObserver(
          [collector](const bt::Transition& t) { collector->transition(t); });
      return nullptr;
    };
    const MissionOutcome outcome = runSimulatedMission(spec);
    record.steps = outcome.steps;
    record.success = outcome.success;
    record.step1_success = outcome.success && outcome.steps == 1;
    record.insertion_error = outcome.achieved_error;
    record.chosen_error = outcome.chosen_error;
    record.tree_status = bt::toString(outcome.tree_status);
    record.failure_stage = outcome.failure_stage;
    record.best_fit_probability = outcome.best_fit_probability;
    record.simulated_seconds = outcome.simulated_seconds;
    record.stage_wall_seconds = outcome.stage_seconds;
    if (outcome.timed_out) {
      record.outcome = "timeout";
      std::ostringstream detail;
      detail << "halted after " << config.mission_timeout << " s wall at step " << outcome.steps;
      record.detail = detail.str();
    } else {
      record.outcome = outcome.success ? "success" : "failure";
      if (!outcome.success) record.detail = failureDetail(outcome, config.success_error);
    }
    if (!outcome.success) {
      const MissionDiagnosis diagnosis = diagnoseMission(outcome, task.mesh, config.success_error);
      record.lost_in = diagnosis.stage;
      record.diagnosis = diagnosis.explanation;
    }
  } catch (const std::exception& error) {
    record.outcome = "error";
    record.detail = error.what();
  } catch (...) {
    record.outcome = "error";
    record.detail = "an exception that is not a std::exception";
  }
  collector->fill(record);
  if (record.outcome == "error") record.steps = static_cast<int>(record.step_records.size());
  record.wall_seconds = secondsSince(started);
  return record;
}

CampaignRunSummary runCampaign(const CampaignConfig& config, const std::filesystem::path& dir,
                               const CampaignRunOptions& options) {
  if (options.jobs < 1) {
    throw std::invalid_argument("jobs = " + std::to_string(options.jobs) + ", expected >= 1");
  }
  checkCampaignTrees(config);
  const std::vector<CampaignMission> all = campaignMissions(config);
  std::vector<CampaignMission> shard;
  std::copy_if(all.begin(), all.end(), std::back_inserter(shard),
               [&](const CampaignMission& m) { return options.shard.holds(m); });
  std::set<int> recorded;
  {
    // Closed again before the workers fork: an SQLite connection must not cross a fork.
    CampaignStore store = CampaignStore::create(dir, config.fields());
    recorded = store.recordedMissions();
    store.noteRun(options.shard.text(), options.jobs);
  }
  std::vector<CampaignMission> pending;
  for (const CampaignMission& mission : shard) {
    if (recorded.count(mission.index) == 0) pending.push_back(mission);
  }
  CampaignRunSummary summary;
  summary.planned = static_cast<int>(shard.size());
  summary.already_recorded = summary.planned - static_cast<int>(pending.size());
  estimation::useLinearAlgebraThreadPolicy();

  const auto started = Clock::now();
  CampaignProgress progress;
  progress.total = summary.planned;
  progress.done = summary.already_recorded;
  progress.done_before = summary.already_recorded;
  const auto count = [&](const CampaignMission& mission, WorkerOutcome outcome, int steps) {
    ++summary.ran;
    ++progress.done;
    if (outcome != WorkerOutcome::kSuccess) ++progress.failures;
    if (outcome == WorkerOutcome::kTimeout || outcome == WorkerOutcome::kError) ++progress.errors;
    progress.elapsed_seconds = secondsSince(started);
    progress.missions_per_second = summary.ran / std::max(progress.elapsed_seconds, 1e-9);
    progress.seconds_left = (progress.total - progress.done) / progress.missions_per_second;
    progress.last = describe(config, mission) + ": " + toString(outcome) + " after " +
                    std::to_string(steps) + " steps";
    if (options.progress) options.progress(progress);
  };

  WorkerPool pool(config, dir, pending, options.max_missions);
  const int jobs = std::min<int>(options.jobs, static_cast<int>(pending.size()));
  for (int k = 0; k < jobs; ++k)
    pool.spawn();
  std::string fatal;
  while (pool.running()) {
    for (const WorkerEvent& event : pool.wait()) {
      const CampaignMission& mission = pending[static_cast<std::size_t>(event.position)];
      switch (event.kind) {
        case WorkerEvent::kRecorded:
          count(mission, event.outcome, event.steps);
          break;
        case WorkerEvent::kDied: {
          // Stopped because another worker could not write: the mission is left to a rerun.
          if (!fatal.empty()) break;
          // The worker died inside this mission: that is the mission's outcome.
          const MissionRecord record = errorRecord(config, mission, event.text, 0.0);
          try {
            CampaignStore::open(dir).record(record);
          } catch (const CampaignMismatch&) {
            // It had recorded the mission just before it died.
          }
          count(mission, WorkerOutcome::kError, 0);
          if (fatal.empty() && pool.workLeft()) pool.spawn();
          break;
        }
        case WorkerEvent::kFatal:
          if (fatal.empty()) fatal = event.text;
          pool.stopAll();
          break;
      }
    }
  }
  if (!fatal.empty()) throw std::runtime_error("campaign worker: " + fatal);
  summary.failures = progress.failures;
  summary.errors = progress.errors;
  summary.wall_seconds = secondsSince(started);
  return summary;
}

}  // namespace tactex::evaluation
