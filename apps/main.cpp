// tactex: run, check and inspect behavior trees for tactile in-hand insertion.
#include <iostream>
#include <string>
#include <vector>

#include "cli_args.hpp"
#include "commands.hpp"
#include "tactex/executive/errors.hpp"
#if TACTEX_WITH_ROBOT_TOOLS
#include "tactex/estimation/linear_algebra_threads.hpp"
#include "tools/tool_commands.hpp"
#endif

namespace {

constexpr const char* kHelp =
    "usage: tactex COMMAND [ARGS]\n"
    "\n"
    "commands:\n"
    "  exec FILE.xml       load a tree and tick it until it is no longer RUNNING\n"
    "  validate FILE.xml   load and check a tree without running it\n"
    "  nodes               list the registered node types and their ports\n"
#if TACTEX_WITH_ROBOT_TOOLS
    "  run [TREE.xml]      run an insertion mission over the simulated grasper (the main job)\n"
    "  sim objects|roll    write the canonical objects and holes, or record a simulated roll\n"
    "  reconstruct         fit the shape belief to a point cloud or to recorded frames\n"
    "  score               score orientations of a belief against a hole\n"
    "  evaluate reconstruction|belief\n"
    "                      the tactile reconstruction, or the shape belief's calibration,\n"
    "                      against the simulator's truth\n"
    "  campaign            run, merge and report evaluation campaigns of many missions\n"
#endif
    "\n"
    "'tactex COMMAND --help' describes a command.\n";

struct Command {
  const char* name;
  int (*run)(const std::vector<std::string>&);
  const char* help;
};

// Built on first use, from main(): some help texts are assembled at start-up (kEvaluateHelp),
// and another translation unit's static initialization has no order relative to this one's.
const std::vector<Command>& commands() {
  static const std::vector<Command> list {
    {"exec", tactex::cli::runExec, tactex::cli::kExecHelp},
        {"validate", tactex::cli::runValidate, tactex::cli::kValidateHelp},
        {"nodes", tactex::cli::runNodes, tactex::cli::kNodesHelp},
#if TACTEX_WITH_ROBOT_TOOLS
        {"run", tactex::cli::runRun, tactex::cli::kRunHelp},
        {"sim", tactex::cli::runSim, tactex::cli::kSimHelp},
        {"reconstruct", tactex::cli::runReconstruct, tactex::cli::kReconstructHelp},
        {"score", tactex::cli::runScore, tactex::cli::kScoreHelp},
        {"evaluate", tactex::cli::runEvaluate, tactex::cli::kEvaluateHelp},
        {"campaign", tactex::cli::runCampaign, tactex::cli::kCampaignHelp},
#endif
  };
  return list;
}

}  // namespace

int main(int argc, char** argv) {
#if TACTEX_WITH_ROBOT_TOOLS
  // Before any command can start a worker: one BLAS thread per worker
  // (linear_algebra_threads.hpp; OPENBLAS_NUM_THREADS overrides it).
  tactex::estimation::useLinearAlgebraThreadPolicy();
#endif
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << kHelp;
    return args.empty() ? 64 : 0;
  }
  for (const Command& command : commands()) {
    if (args[0] != command.name) continue;
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    for (const std::string& arg : rest) {
      if (arg == "--help" || arg == "-h") {
        std::cout << command.help;
        return 0;
      }
    }
    try {
      return command.run(rest);
    } catch (const tactex::cli::UsageError& e) {
      std::cerr << "tactex " << command.name << ": " << e.what() << "\n\n" << command.help;
      return 64;
    } catch (const tactex::bt::LoadError& e) {
      std::cerr << "tactex " << command.name << ": error: " << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "tactex " << command.name << ": error: " << e.what() << "\n";
      return 3;
    }
  }
  std::cerr << "tactex: unknown command '" << args[0] << "'\n\n" << kHelp;
  return 64;
}
