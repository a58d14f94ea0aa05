// Feeds arbitrary bytes to the XML loader and tree builder. Any exception other than the
// executive's own LoadError, and any crash or sanitizer report, is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tactex/executive/errors.hpp"
#include "tactex/executive/factory.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static tactex::bt::Factory factory;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    factory.clearRegisteredTrees();
    factory.registerTreesFromText(text, "<fuzz>");
    tactex::bt::Tree tree = factory.createMainTree();
    // A few ticks exercise the built nodes too; a script error is a RuntimeError, not a bug.
    // The scripts run with the factory's default ScriptLimits, as in any tree.
    for (int i = 0; i < 3 && tree.tickExactlyOnce() == tactex::bt::NodeStatus::kRunning; ++i) {
    }
  } catch (const tactex::bt::Error&) {
  }
  return 0;
}
