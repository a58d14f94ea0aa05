// tactex exec / validate / nodes.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "cli_args.hpp"
#include "commands.hpp"
#include "json_output.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/executive/json.hpp"
#include "tactex/executive/loggers.hpp"
#include "tactex/executive/sqlite_logger.hpp"
#if TACTEX_WITH_ROBOT_TOOLS
#include "tactex/nodes/register_insertion_nodes.hpp"
#endif

namespace tactex::cli {

const char* const kExecHelp =
    "usage: tactex exec FILE.xml [--tree ID] [--max-ticks N] [--log-json PATH]\n"
    "                   [--log-sqlite PATH] [--console-log] [--plugin LIB.so]...\n"
    "       tactex exec FILE.xml --ticks N --stats\n"
    "\n"
    "Loads FILE.xml (BTCPP_format 4) and ticks its main tree (main_tree_to_execute, the only\n"
    "tree, or --tree ID) until it is no longer RUNNING. It sleeps between ticks only while a node\n"
    "waits for time or another thread. Prints one JSON line on stdout:\n"
    "  {\"status\":\"SUCCESS\",\"blackboard\":{...}}   (every entry of the root blackboard)\n"
    "Exit status: 0 for SUCCESS, FAILURE or SKIPPED; 1 when --max-ticks stopped a RUNNING tree;\n"
    "2 when the tree cannot be loaded; 3 when a tick fails; 64 for a bad command line.\n"
    "\n"
    "  --tree ID          run this tree instead of the main one\n"
    "  --max-ticks N      stop (halting the tree) after N root ticks\n"
    "  --log-json PATH    write every node transition as JSON lines\n"
    "  --log-sqlite PATH  record the XML and every transition in an SQLite file\n"
    "  --console-log      print transitions on stderr\n"
    "  --plugin LIB.so    load node types from a plugin first (repeatable)\n"
    "  --ticks N          tick exactly N times, restarting a finished root (profiling)\n"
    "  --stats            with --ticks: print load_ms, nodes, ticks, ns_per_tick on stderr\n";

const char* const kValidateHelp =
    "usage: tactex validate FILE.xml [--tree ID] [--plugin LIB.so]...\n"
    "\n"
    "Loads FILE.xml and builds its main tree (or --tree ID) without ticking it: checks the XML,\n"
    "node IDs, ports, port types, scripts and subtrees. Prints 'ok: N nodes' or the error.\n";

const char* const kNodesHelp =
    "usage: tactex nodes [--model] [--all] [--plugin LIB.so]...\n"
    "\n"
    "Lists every registered node type with its ports. --model prints the <TreeNodesModel> XML\n"
    "that Groot2 reads instead (custom nodes only, unless --all).\n";

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// `declare_mission_nodes`: validate and nodes also know the insertion nodes, registered over an
// empty context that no tree built here ever ticks (run missions with `tactex run`).
std::unique_ptr<bt::Factory> makeFactory(const ParsedArgs& parsed,
                                         bool declare_mission_nodes = false) {
  auto factory = std::make_unique<bt::Factory>();
#if TACTEX_WITH_ROBOT_TOOLS
  static nodes::MissionContext declaration_only;
  if (declare_mission_nodes) nodes::registerInsertionNodes(*factory, declaration_only);
#else
  (void)declare_mission_nodes;
#endif
  for (const std::string& plugin : parsed.all("--plugin"))
    factory->loadPlugin(plugin);
  return factory;
}

bt::Tree loadTree(bt::Factory& factory, const ParsedArgs& parsed) {
  if (parsed.positional.size() != 1) throw UsageError("expects exactly one FILE.xml");
  factory.registerTreesFromFile(parsed.positional.front());
  if (auto id = parsed.value("--tree")) return factory.createTree(*id);
  return factory.createMainTree();
}

void printResult(bt::NodeStatus status, bt::Tree& tree) {
  std::string line = "{\"status\":" + bt::jsonQuote(bt::toString(status)) +
                     ",\"blackboard\":" + jsonBlackboard(*tree.rootBlackboard()) + "}\n";
  std::fwrite(line.data(), 1, line.size(), stdout);
  std::fflush(stdout);
}

}  // namespace

int runExec(const std::vector<std::string>& args) {
  const ParsedArgs parsed = parseArgs(
      args, {"--tree", "--max-ticks", "--log-json", "--log-sqlite", "--plugin", "--ticks"},
      {"--stats", "--console-log"});
  if (parsed.has("--stats") && !parsed.has("--ticks")) throw UsageError("--stats needs --ticks N");

  const auto load_start = Clock::now();
  auto factory = makeFactory(parsed);
  bt::Tree tree = loadTree(*factory, parsed);
  const double load_ms = millisecondsSince(load_start);

  std::optional<bt::ConsoleLogger> console;
  std::optional<bt::JsonLinesLogger> json_log;
  std::optional<bt::SqliteLogger> sqlite_log;
  if (parsed.has("--console-log")) console.emplace(tree, std::cerr);
  if (auto path = parsed.value("--log-json")) json_log.emplace(tree, *path);
  if (auto path = parsed.value("--log-sqlite")) sqlite_log.emplace(tree, *path);

  bt::NodeStatus status = bt::NodeStatus::kIdle;
  if (parsed.has("--ticks")) {
    const std::uint64_t ticks = parsed.count("--ticks", 0);
    const auto tick_start = Clock::now();
    for (std::uint64_t i = 0; i < ticks; ++i)
      status = tree.tickExactlyOnce();
    const double tick_ns =
        std::chrono::duration<double, std::nano>(Clock::now() - tick_start).count();
    if (parsed.has("--stats")) {
      std::fprintf(stderr, "{\"load_ms\":%.3f,\"nodes\":%zu,\"ticks\":%llu,\"ns_per_tick\":%.1f}\n",
                   load_ms, tree.nodeCount(), static_cast<unsigned long long>(ticks),
                   ticks > 0 ? tick_ns / static_cast<double>(ticks) : 0.0);
    }
  } else {
    status = tree.tickWhileRunning(std::chrono::milliseconds(100), parsed.count("--max-ticks", 0));
  }
  const bool stopped_running = status == bt::NodeStatus::kRunning;
  if (stopped_running) tree.haltTree();
  printResult(status, tree);
  return stopped_running && !parsed.has("--ticks") ? 1 : 0;
}

int runValidate(const std::vector<std::string>& args) {
  const ParsedArgs parsed = parseArgs(args, {"--tree", "--plugin"}, {});
  auto factory = makeFactory(parsed, true);
  bt::Tree tree = loadTree(*factory, parsed);
  std::cout << "ok: " << parsed.positional.front() << ": " << tree.nodeCount() << " nodes, "
            << tree.subtrees().size() << " tree instances\n";
  return 0;
}

int runNodes(const std::vector<std::string>& args) {
  const ParsedArgs parsed = parseArgs(args, {"--plugin"}, {"--model", "--all"});
  auto factory = makeFactory(parsed, true);
  if (parsed.has("--model")) {
    std::cout << factory->treeNodesModelXml(parsed.has("--all"));
    return 0;
  }
  for (const auto& [id, manifest] : factory->manifests()) {
    std::cout << id << " (" << bt::toString(manifest.kind) << ")";
    if (!manifest.description.empty()) std::cout << ": " << manifest.description;
    std::cout << "\n";
    for (const bt::PortInfo& port : manifest.ports) {
      std::cout << "    " << bt::toString(port.direction) << " " << port.name << " : "
                << port.type.name;
      if (port.default_text) std::cout << " = \"" << *port.default_text << "\"";
      if (port.required) std::cout << " (required)";
      if (!port.description.empty()) std::cout << "  -- " << port.description;
      std::cout << "\n";
    }
  }
  return 0;
}

}  // namespace tactex::cli
