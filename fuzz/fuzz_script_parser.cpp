// Feeds arbitrary bytes to the script compiler, and runs what compiles on a blackboard.
// Only ScriptSyntaxError (compile) and RuntimeError (run) are allowed to come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tactex/executive/blackboard.hpp"
#include "tactex/executive/errors.hpp"
#include "tactex/executive/script.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string code(reinterpret_cast<const char*>(data), size);
  tactex::bt::Script script;
  try {
    script = tactex::bt::Script::compile(code);
  } catch (const tactex::bt::ScriptSyntaxError&) {
    return 0;
  }
  auto blackboard = tactex::bt::Blackboard::create();
  blackboard->set("x", tactex::bt::Value(3));
  blackboard->set("s", tactex::bt::Value("text"));
  try {
    // The limits every tree gets by default, so what the fuzzer finds is what a tree would do
    // (a ScriptLimitError is a RuntimeError).
    script.run(*blackboard, nullptr, tactex::bt::ScriptLimits{});
  } catch (const tactex::bt::RuntimeError&) {
  }
  return 0;
}
