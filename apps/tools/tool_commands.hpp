// The robot-side tools of the tactex program (full build only): simulate objects and rolls,
// reconstruct beliefs, score orientations, evaluate the reconstruction against the truth.
#pragma once

#include <string>
#include <vector>

namespace tactex::cli {

int runSim(const std::vector<std::string>& args);
int runRun(const std::vector<std::string>& args);
int runReconstruct(const std::vector<std::string>& args);
int runScore(const std::vector<std::string>& args);
int runEvaluate(const std::vector<std::string>& args);
int runCampaign(const std::vector<std::string>& args);
// `tactex evaluate belief` (evaluate_belief_command.cpp), reached through runEvaluate.
int runBeliefEvaluation(const std::vector<std::string>& args);
const std::string& evaluateBeliefHelp();

extern const char* const kSimHelp;
extern const char* const kRunHelp;
extern const char* const kReconstructHelp;
extern const char* const kScoreHelp;
// Built at start-up (it lists the world parameters from their lists): read it from main() on,
// not from another translation unit's static initializer.
extern const char* const kEvaluateHelp;
extern const char* const kCampaignHelp;

}  // namespace tactex::cli
