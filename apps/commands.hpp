// The tactex sub-commands. Each returns the process exit code and throws UsageError for bad
// command lines; other exceptions are reported by main().
#pragma once

#include <string>
#include <vector>

namespace tactex::cli {

int runExec(const std::vector<std::string>& args);
int runValidate(const std::vector<std::string>& args);
int runNodes(const std::vector<std::string>& args);

extern const char* const kExecHelp;
extern const char* const kValidateHelp;
extern const char* const kNodesHelp;

}  // namespace tactex::cli
