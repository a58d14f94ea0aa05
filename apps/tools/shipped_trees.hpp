// Where the tactex program finds the shipped trees: $TACTEX_TREES, then <prefix>/share/tactex/
// trees beside the installed program, then the source tree's trees/ (a build-tree program).
#pragma once

#include <filesystem>

namespace tactex::cli {

// The first of those folders that holds insert_unknown_object.xml. Throws std::runtime_error
// naming TACTEX_TREES when none does.
[[nodiscard]] std::filesystem::path shippedTreesDirectory();

}  // namespace tactex::cli
