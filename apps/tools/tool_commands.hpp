// The robot-side tools of the tactex program (full build only): simulate objects and rolls,
// reconstruct beliefs, score orientations.
#pragma once

#include <string>
#include <vector>

namespace tactex::cli {

int runSim(const std::vector<std::string>& args);
int runRun(const std::vector<std::string>& args);
int runReconstruct(const std::vector<std::string>& args);
int runScore(const std::vector<std::string>& args);
int runCampaign(const std::vector<std::string>& args);

extern const char* const kSimHelp;
extern const char* const kRunHelp;
extern const char* const kReconstructHelp;
extern const char* const kScoreHelp;
extern const char* const kCampaignHelp;

}  // namespace tactex::cli
