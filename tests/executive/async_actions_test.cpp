// Actions that take several ticks: StatefulActionNode callbacks, ThreadedAction (worker thread,
// cooperative halt, exceptions, wake-ups), emitWakeUpSignal, and blackboard use from a thread.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tactex/executive/blackboard.hpp"
#include "tactex/executive/errors.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/executive/tree.hpp"
#include "tactex/executive/tree_node.hpp"

namespace tactex::bt {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

double msSince(Clock::time_point start, Clock::time_point end = Clock::now()) {
  return std::chrono::duration<double, std::milli>(end - start).count();
}

// ---- a scripted StatefulActionNode -------------------------------------------------------

struct StatefulPlan {
  NodeStatus on_start = NodeStatus::kRunning;
  int runs_per_activation = 2;  // onRunning returns SUCCESS on this call of an activation
  int starts = 0;
  int runs = 0;
  int halts = 0;
  std::vector<NodeStatus> status_seen_in_start;
  std::vector<NodeStatus> status_seen_in_running;
};

class Stepper : public StatefulActionNode {
 public:
  Stepper(const std::string& name, NodeConfig config, StatefulPlan* plan)
      : StatefulActionNode(name, std::move(config)), plan_(plan) {}

 protected:
  NodeStatus onStart() override {
    ++plan_->starts;
    plan_->status_seen_in_start.push_back(status());
    runs_this_activation_ = 0;
    return plan_->on_start;
  }
  NodeStatus onRunning() override {
    ++plan_->runs;
    plan_->status_seen_in_running.push_back(status());
    return ++runs_this_activation_ >= plan_->runs_per_activation ? NodeStatus::kSuccess
                                                                 : NodeStatus::kRunning;
  }
  void onHalted() override { ++plan_->halts; }

 private:
  StatefulPlan* plan_;
  int runs_this_activation_ = 0;
};

// ---- a scripted ThreadedAction -----------------------------------------------------------

struct JobControl {
  std::atomic<int> work_ms{0};  // < 0: work until halted
  std::atomic<bool> throw_in_run{false};
  std::atomic<bool> saw_halt{false};
  std::atomic<int> runs{0};
  std::atomic<NodeStatus> result{NodeStatus::kSuccess};
  std::mutex mutex;
  std::thread::id run_thread;
  Clock::time_point finished_at;
};

class Job : public ThreadedAction {
 public:
  Job(const std::string& name, NodeConfig config, JobControl* control)
      : ThreadedAction(name, std::move(config)), control_(control) {}

 protected:
  NodeStatus run() override {
    ++control_->runs;
    {
      std::lock_guard<std::mutex> lock(control_->mutex);
      control_->run_thread = std::this_thread::get_id();
    }
    const int work = control_->work_ms.load();
    const auto until = Clock::now() + milliseconds(work);
    while (work < 0 || Clock::now() < until) {
      if (isHaltRequested()) {
        control_->saw_halt = true;
        return NodeStatus::kFailure;
      }
      std::this_thread::sleep_for(milliseconds(1));
    }
    if (control_->throw_in_run) throw std::runtime_error("boom from run()");
    {
      std::lock_guard<std::mutex> lock(control_->mutex);
      control_->finished_at = Clock::now();
    }
    return control_->result.load();
  }

 private:
  JobControl* control_;
};

// Writes 1..count to its output port from the worker thread.
class CountingWriter : public ThreadedAction {
 public:
  using ThreadedAction::ThreadedAction;
  static PortList providedPorts() {
    return {OutputPort<int>("out"), InputPort<int>("count", "2000", "how many values")};
  }

 protected:
  NodeStatus run() override {
    const int count = requireInput<int>("count");
    for (int i = 1; i <= count; ++i) {
      setOutput("out", i);
      if (i % 64 == 0) std::this_thread::yield();
    }
    return NodeStatus::kSuccess;
  }
};

// Reads its input on every tick (on the tree thread) until it sees `until`.
struct ReaderLog {
  int reads = 0;
  int went_backwards = 0;
  int last = 0;
};

class MonotonicReader : public StatefulActionNode {
 public:
  MonotonicReader(const std::string& name, NodeConfig config, ReaderLog* log)
      : StatefulActionNode(name, std::move(config)), log_(log) {}
  static PortList providedPorts() { return {InputPort<int>("in"), InputPort<int>("until")}; }

 protected:
  NodeStatus onStart() override { return onRunning(); }
  NodeStatus onRunning() override {
    ++log_->reads;
    const int value = getInput<int>("in").value_or(0);
    if (value < log_->last) ++log_->went_backwards;
    log_->last = value;
    return value >= requireInput<int>("until") ? NodeStatus::kSuccess : NodeStatus::kRunning;
  }
  void onHalted() override {}

 private:
  ReaderLog* log_;
};

// Waits for a helper thread that emits the wake-up signal after delay_ms.
struct ExternalSignal {
  int delay_ms = 30;
  std::atomic<bool> fired{false};
  Clock::time_point fired_at;
};

class ExternalWait : public StatefulActionNode {
 public:
  ExternalWait(const std::string& name, NodeConfig config, ExternalSignal* signal)
      : StatefulActionNode(name, std::move(config)), signal_(signal) {}
  ~ExternalWait() override { join(); }

 protected:
  NodeStatus onStart() override {
    signal_->fired = false;
    helper_ = std::thread([this] {
      std::this_thread::sleep_for(milliseconds(signal_->delay_ms));
      signal_->fired_at = Clock::now();
      signal_->fired = true;
      emitWakeUpSignal();
    });
    waitForWakeUp();
    return NodeStatus::kRunning;
  }
  NodeStatus onRunning() override {
    if (signal_->fired) {
      join();
      return NodeStatus::kSuccess;
    }
    waitForWakeUp();
    return NodeStatus::kRunning;
  }
  void onHalted() override { join(); }

 private:
  void join() {
    if (helper_.joinable()) helper_.join();
  }
  ExternalSignal* signal_;
  std::thread helper_;
};

// Emits a wake-up from inside its first tick, then succeeds.
class EagerStep : public StatefulActionNode {
 public:
  EagerStep(const std::string& name, NodeConfig config, int* ticks)
      : StatefulActionNode(name, std::move(config)), ticks_(ticks) {}

 protected:
  NodeStatus onStart() override {
    ++*ticks_;
    emitWakeUpSignal();
    return NodeStatus::kRunning;
  }
  NodeStatus onRunning() override {
    ++*ticks_;
    return NodeStatus::kSuccess;
  }
  void onHalted() override {}

 private:
  int* ticks_;
};

class AsyncActions : public ::testing::Test {
 protected:
  void SetUp() override {
    registerWith<Stepper>("Stepper", &plan_);
    registerWith<Job>("Job", &job_);
    factory_.registerNodeType<CountingWriter>("CountingWriter");
    registerWith<MonotonicReader>("Reader", &reader_log_, MonotonicReader::providedPorts());
    registerWith<ExternalWait>("ExternalWait", &signal_);
    registerWith<EagerStep>("Eager", &eager_ticks_);
  }

  template <typename Node, typename Shared>
  void registerWith(const std::string& id, Shared* shared, PortList ports = {}) {
    factory_.registerBuilder(
        NodeManifest{id, NodeKind::kAction, std::move(ports), {}, false},
        [shared](const std::string& name, NodeConfig config) -> std::unique_ptr<TreeNode> {
          return std::make_unique<Node>(name, std::move(config), shared);
        });
  }

  Tree build(const std::string& body) {
    factory_.registerTreesFromText(
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">" + body + "</BehaviorTree></root>",
        "async.xml");
    return factory_.createTree("Main", board_);
  }

  Factory factory_;
  Blackboard::Ptr board_ = Blackboard::create();
  StatefulPlan plan_;
  JobControl job_;
  ReaderLog reader_log_;
  ExternalSignal signal_;
  int eager_ticks_ = 0;
};

// ---- StatefulActionNode ------------------------------------------------------------------

TEST_F(AsyncActions, StatefulOnStartThenOnRunning) {
  Tree tree = build("<Stepper/>");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::kRunning);
  EXPECT_EQ(plan_.starts, 1);
  EXPECT_EQ(plan_.runs, 0);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::kRunning);
  EXPECT_EQ(plan_.starts, 1);
  EXPECT_EQ(plan_.runs, 1);
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(plan_.runs, 2);
  EXPECT_EQ(plan_.halts, 0);
  EXPECT_EQ(plan_.status_seen_in_start, std::vector<NodeStatus>{NodeStatus::kIdle});
  EXPECT_EQ(plan_.status_seen_in_running,
            (std::vector<NodeStatus>{NodeStatus::kRunning, NodeStatus::kRunning}));
  // A new activation starts with onStart again.
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::kRunning);
  EXPECT_EQ(plan_.starts, 2);
}

TEST_F(AsyncActions, StatefulMayCompleteInOnStart) {
  plan_.on_start = NodeStatus::kFailure;
  Tree tree = build("<Stepper/>");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::kFailure);
  plan_.on_start = NodeStatus::kSuccess;
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(plan_.starts, 2);
  EXPECT_EQ(plan_.runs, 0);
}

TEST_F(AsyncActions, StatefulOnHaltedOnlyWhileRunning) {
  Tree tree = build("<Stepper/>");
  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::kRunning);
  tree.haltTree();
  EXPECT_EQ(plan_.halts, 1);
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::kIdle);
  // After a halt the next tick is a fresh start.
  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::kRunning);
  EXPECT_EQ(plan_.starts, 2);
  EXPECT_EQ(plan_.runs, 0);
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::kSuccess);
  tree.haltTree();
  EXPECT_EQ(plan_.halts, 1) << "a completed node is not halted";
}

TEST_F(AsyncActions, StatefulHaltedByItsParent) {
  board_->set("keep", Value(1));
  Tree tree = build(R"(<ReactiveSequence>
      <ScriptCondition code="keep == 1"/>
      <Stepper/>
    </ReactiveSequence>)");
  plan_.runs_per_activation = 100;
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kRunning);
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kRunning);
  board_->set("keep", Value(0));
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kFailure);
  EXPECT_EQ(plan_.halts, 1);
  EXPECT_EQ(plan_.starts, 1);
  EXPECT_EQ(plan_.runs, 1);
}

// ---- ThreadedAction ----------------------------------------------------------------------

TEST_F(AsyncActions, ThreadedRunsOnAnotherThread) {
  job_.work_ms = 60;
  Tree tree = build("<Job/>");
  const auto start = Clock::now();
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::kRunning);
  EXPECT_LT(msSince(start), 150.0) << "the tick must not wait for run()";
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::kSuccess);
  EXPECT_EQ(job_.runs.load(), 1);
  std::lock_guard<std::mutex> lock(job_.mutex);
  EXPECT_NE(job_.run_thread, std::thread::id());
  EXPECT_NE(job_.run_thread, std::this_thread::get_id());
}

TEST_F(AsyncActions, ThreadedResultIsTheNodeStatus) {
  job_.result = NodeStatus::kFailure;
  Tree tree = build("<Job/>");
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::kFailure);
  job_.result = NodeStatus::kSuccess;
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::kSuccess);
  EXPECT_EQ(job_.runs.load(), 2) << "each activation runs run() again";
}

TEST_F(AsyncActions, ThreadedHaltIsCooperativeAndPrompt) {
  job_.work_ms = -1;  // until halted
  Tree tree = build("<Job/>");
  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::kRunning);
  std::this_thread::sleep_for(milliseconds(10));
  const auto start = Clock::now();
  tree.haltTree();
  EXPECT_LT(msSince(start), 200.0);
  EXPECT_TRUE(job_.saw_halt.load());
  EXPECT_EQ(tree.rootNode()->status(), NodeStatus::kIdle);
  // The next activation is a new run() whose halt flag is clear again.
  job_.saw_halt = false;
  job_.work_ms = 5;
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::kSuccess);
  EXPECT_FALSE(job_.saw_halt.load());
  EXPECT_EQ(job_.runs.load(), 2);
}

TEST_F(AsyncActions, ThreadedExceptionSurfacesFromTheTick) {
  job_.throw_in_run = true;
  Tree tree = build(R"(<Sequence><Job name="thrower"/></Sequence>)");
  try {
    tree.tickWhileRunning();
    FAIL() << "the exception thrown by run() was lost";
  } catch (const RuntimeError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("boom from run()"), std::string::npos) << message;
    EXPECT_NE(message.find("thrower"), std::string::npos) << message;
  }
  // The tree stays usable: it can be halted and run again.
  tree.haltTree();
  job_.throw_in_run = false;
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::kSuccess);
}

TEST_F(AsyncActions, ThreadFinishingWakesTheTickLoop) {
  job_.work_ms = 30;
  Tree tree = build("<Job/>");
  const auto start = Clock::now();
  EXPECT_EQ(tree.tickWhileRunning(milliseconds(1000)), NodeStatus::kSuccess);
  const auto end = Clock::now();
  Clock::time_point finished;
  {
    std::lock_guard<std::mutex> lock(job_.mutex);
    finished = job_.finished_at;
  }
  EXPECT_LT(msSince(finished, end), 300.0) << "the finished thread must cut the 1000 ms sleep";
  EXPECT_LT(msSince(start, end), 500.0);
}

TEST_F(AsyncActions, TimeoutHaltsAThreadedAction) {
  job_.work_ms = -1;
  Tree tree = build(R"(<Timeout msec="30"><Job/></Timeout>)");
  const auto start = Clock::now();
  EXPECT_EQ(tree.tickWhileRunning(milliseconds(1000)), NodeStatus::kFailure);
  const double elapsed = msSince(start);
  EXPECT_GE(elapsed, 29.0);
  EXPECT_LT(elapsed, 300.0);
  EXPECT_TRUE(job_.saw_halt.load());
}

TEST_F(AsyncActions, SeveralThreadedActionsInParallel) {
  job_.work_ms = 40;
  Tree tree = build(R"(<Parallel><Job name="j1"/><Job name="j2"/><Job name="j3"/></Parallel>)");
  const auto start = Clock::now();
  EXPECT_EQ(tree.tickWhileRunning(milliseconds(1000)), NodeStatus::kSuccess);
  EXPECT_EQ(job_.runs.load(), 3);
  EXPECT_LT(msSince(start), 110.0) << "the three runs overlap instead of running one by one";
}

// ---- wake-up signal ----------------------------------------------------------------------

TEST_F(AsyncActions, WakeUpFromAnotherThreadCutsTheSleep) {
  signal_.delay_ms = 30;
  Tree tree = build("<ExternalWait/>");
  const auto start = Clock::now();
  EXPECT_EQ(tree.tickWhileRunning(milliseconds(1000)), NodeStatus::kSuccess);
  const auto end = Clock::now();
  ASSERT_TRUE(signal_.fired.load());
  EXPECT_LT(msSince(signal_.fired_at, end), 300.0);
  EXPECT_LT(msSince(start, end), 500.0);
}

TEST_F(AsyncActions, WakeUpDuringATickMakesTickOnceTickAgain) {
  Tree tree = build("<Eager/>");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kSuccess);
  EXPECT_EQ(eager_ticks_, 2);
}

TEST_F(AsyncActions, TickExactlyOnceIgnoresTheWakeUp) {
  Tree tree = build("<Eager/>");
  EXPECT_EQ(tree.tickExactlyOnce(), NodeStatus::kRunning);
  EXPECT_EQ(eager_ticks_, 1);
}

TEST_F(AsyncActions, TickOnceWithoutWakeUpTicksOnce) {
  plan_.runs_per_activation = 5;
  Tree tree = build("<Stepper/>");
  EXPECT_EQ(tree.tickOnce(), NodeStatus::kRunning);
  EXPECT_EQ(plan_.starts, 1);
  EXPECT_EQ(plan_.runs, 0);
}

// ---- blackboard from a thread ------------------------------------------------------------

TEST_F(AsyncActions, ThreadedWriterAndTreeReaderShareAnEntry) {
  Tree tree = build(R"(<Parallel>
      <CountingWriter out="{progress}" count="3000"/>
      <Reader in="{progress}" until="3000"/>
    </Parallel>)");
  EXPECT_EQ(tree.tickWhileRunning(milliseconds(1)), NodeStatus::kSuccess);
  EXPECT_EQ(board_->get("progress"), Value(3000));
  EXPECT_GT(reader_log_.reads, 0);
  EXPECT_EQ(reader_log_.went_backwards, 0);
  EXPECT_EQ(reader_log_.last, 3000);
}

TEST_F(AsyncActions, TestThreadReadsWhileTheWorkerWrites) {
  Tree tree = build(R"(<CountingWriter out="{progress}" count="20000"/>)");
  ASSERT_EQ(tree.tickExactlyOnce(), NodeStatus::kRunning);
  int last = 0;
  int backwards = 0;
  int observations = 0;
  const auto deadline = Clock::now() + std::chrono::seconds(5);
  while (last < 20000 && Clock::now() < deadline) {
    const auto value = board_->get<int>("progress");
    if (value) {
      if (*value < last) ++backwards;
      last = *value;
      ++observations;
    }
  }
  EXPECT_EQ(backwards, 0);
  EXPECT_EQ(last, 20000);
  EXPECT_GT(observations, 0);
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::kSuccess);
}

}  // namespace
}  // namespace tactex::bt
