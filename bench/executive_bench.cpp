// Tick and load costs of the behavior-tree engine, on the four shapes the issue compares with
// BehaviorTree.CPP 4.10 (Release, this machine): ~210 ns per node per tick for a flat Sequence
// of 1000 AlwaysSuccess, ~240 ns per node for a balanced Sequence/Fallback tree of ~3000 nodes,
// ~620 ns per ScriptCondition in a ReactiveSequence of 100, ~8 ms to load a 1000-node file.
// And the script limits' bar (issue 17): the 257-byte tree whose 32 chained `s += s` double a
// string fails its Script node well within 100 ms.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tactex/executive/errors.hpp"
#include "tactex/executive/factory.hpp"

namespace {

using tactex::bt::Factory;
using tactex::bt::NodeStatus;
using tactex::bt::Tree;

std::string document(const std::string& body) {
  return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\">" + body + "</BehaviorTree></root>";
}

std::string flatSequence(int leaves) {
  std::string body = "<Sequence>";
  for (int i = 0; i < leaves; ++i)
    body += "<AlwaysSuccess/>";
  return document(body + "</Sequence>");
}

// A balanced tree whose levels alternate Sequence and Fallback, with leaves chosen so that
// every node is ticked on every tick (Fallback children fail except the last one).
std::string balancedNode(int depth, bool sequence, bool want_success, int branching) {
  if (depth == 0) return want_success ? "<AlwaysSuccess/>" : "<AlwaysFailure/>";
  std::string xml = sequence ? "<Sequence>" : "<Fallback>";
  for (int i = 0; i < branching; ++i) {
    const bool last = i + 1 == branching;
    // Sequence: all succeed, but the last fails when the Sequence must fail.
    // Fallback: all fail, but the last succeeds when the Fallback must succeed.
    const bool child_success = sequence ? (want_success || !last) : (want_success && last);
    xml += balancedNode(depth - 1, !sequence, child_success, branching);
  }
  return xml + (sequence ? "</Sequence>" : "</Fallback>");
}

std::string reactiveConditions(int conditions) {
  std::string body = "<Sequence><Script code=\"x := 1; y := 2.0\"/><ReactiveSequence>";
  for (int i = 0; i < conditions; ++i)
    body += "<ScriptCondition code=\"x &lt; 1000 &amp;&amp; y > 1.0\"/>";
  return document(body + "</ReactiveSequence></Sequence>");
}

// 1000 nodes of the kinds real task trees use: controls, scripts, ports, conditions.
std::string mixedThousand() {
  std::string body = "<Sequence><Script code=\"n := 0; limit := 10\"/>";
  int nodes = 2;
  int group = 0;
  while (nodes + 6 <= 1000) {
    const std::string g = std::to_string(group++);
    body += "<Fallback name=\"f" + g + "\"><ScriptCondition code=\"n &gt; limit\"/>";
    body += "<Sequence><Script code=\"n += 1\" _skipIf=\"n &lt; 0\"/>";
    body += "<Repeat num_cycles=\"1\"><AlwaysSuccess/></Repeat></Sequence></Fallback>";
    nodes += 6;
  }
  while (nodes++ < 1000)
    body += "<AlwaysSuccess/>";
  return document(body + "</Sequence>");
}

void tickBench(benchmark::State& state, const std::string& xml) {
  Factory factory;
  Tree tree = factory.createTreeFromText(xml);
  NodeStatus status = NodeStatus::kIdle;
  for (auto _ : state) {
    status = tree.tickExactlyOnce();
    benchmark::DoNotOptimize(status);
  }
  if (status != NodeStatus::kSuccess && status != NodeStatus::kFailure) {
    state.SkipWithError("the benchmark tree did not complete in one tick");
  }
  state.counters["nodes"] = static_cast<double>(tree.nodeCount());
  // Time per node and tick, the figure the BehaviorTree.CPP numbers are given in.
  state.counters["ns_per_node"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(tree.nodeCount()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_FlatSequence1000(benchmark::State& state) {
  tickBench(state, flatSequence(1000));
}
void BM_BalancedSequenceFallback(benchmark::State& state) {
  tickBench(state, document(balancedNode(7, true, true, 3)));  // 3280 nodes
}

void BM_ReactiveScriptConditions100(benchmark::State& state) {
  Factory factory;
  Tree tree = factory.createTreeFromText(reactiveConditions(100));
  tree.tickExactlyOnce();  // runs the Script that creates x and y
  for (auto _ : state)
    benchmark::DoNotOptimize(tree.tickExactlyOnce());
  state.counters["ns_per_condition"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 100.0,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Each run builds the tree anew, so every iteration doubles the string from 'x' again until
// max_string_length (1 MiB) stops it.
void BM_DoublingScriptFailsAtItsLimit(benchmark::State& state) {
  const std::string xml = document("<Script code=\"s:='x'; " + [] {
    std::string chain;
    for (int i = 0; i < 32; ++i)
      chain += "s += ";
    return chain;
  }() + "'x'\"/>");
  Factory factory;
  for (auto _ : state) {
    Tree tree = factory.createTreeFromText(xml);
    try {
      tree.tickWhileRunning();
      state.SkipWithError("the doubling script ran to its end: no limit stopped it");
      break;
    } catch (const tactex::bt::NodeExecutionError&) {
    }
  }
  state.counters["tree_bytes"] = static_cast<double>(xml.size());
}

void loadBench(benchmark::State& state, const std::string& xml) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("tactex_bench_" + std::to_string(std::hash<std::string>{}(xml)) + ".xml");
  std::ofstream(path) << xml;
  Factory factory;
  std::size_t nodes = 0;
  for (auto _ : state) {
    Tree tree = factory.createTreeFromFile(path.string());
    nodes = tree.nodeCount();
    benchmark::DoNotOptimize(tree.rootNode());
  }
  state.counters["nodes"] = static_cast<double>(nodes);
  std::filesystem::remove(path);
}

void BM_LoadFlat1000(benchmark::State& state) {
  loadBench(state, flatSequence(999));
}
void BM_LoadMixed1000(benchmark::State& state) {
  loadBench(state, mixedThousand());
}

}  // namespace

BENCHMARK(BM_FlatSequence1000);
BENCHMARK(BM_BalancedSequenceFallback);
BENCHMARK(BM_ReactiveScriptConditions100);
BENCHMARK(BM_DoublingScriptFailsAtItsLimit)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadFlat1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadMixed1000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
