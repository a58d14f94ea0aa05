#include "shipped_trees.hpp"

#include <cstdlib>
#include <stdexcept>
#include <vector>

namespace tactex::cli {

std::filesystem::path shippedTreesDirectory() {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("TACTEX_TREES")) candidates.emplace_back(env);
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (!error) {
    candidates.push_back(exe.parent_path() / "../share/tactex/trees");
    candidates.push_back(exe.parent_path() / "../../trees");  // the build tree's bin/
  }
  candidates.emplace_back(TACTEX_SOURCE_TREES);
  for (const fs::path& dir : candidates) {
    if (fs::is_regular_file(dir / "insert_unknown_object.xml")) return fs::weakly_canonical(dir);
  }
  throw std::runtime_error(
      "cannot find the shipped trees (insert_unknown_object.xml); set TACTEX_TREES or name the "
      "tree files");
}

}  // namespace tactex::cli
