// Script resource limits: the length of a string a script builds, the bytes one run may
// allocate for values, the steps one run may take, and how a tree reports a script that
// exceeds one.
#include <gtest/gtest.h>

#include <chrono>
#include <cstddef>
#include <fstream>
#include <iostream>
#include <string>

#include "tactex/executive/blackboard.hpp"
#include "tactex/executive/errors.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/executive/script.hpp"
#include "tactex/executive/tree.hpp"

namespace tactex::bt {
namespace {

// The message of the ScriptLimitError the script throws, or "" when it throws none.
std::string limitErrorOf(const std::string& code, Blackboard& board, const ScriptLimits& limits) {
  try {
    Script::compile(code).run(board, nullptr, limits);
  } catch (const ScriptLimitError& error) {
    return error.what();
  }
  return {};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ScriptLimits, DefaultsAreFarAboveWhatATreeNeeds) {
  const ScriptLimits limits;
  EXPECT_EQ(limits.max_string_length, std::size_t{1} << 20);
  EXPECT_EQ(limits.max_allocated_bytes, std::size_t{16} << 20);
  EXPECT_EQ(limits.max_steps, 1'000'000u);
}

TEST(ScriptLimits, StringLengthIsCheckedBeforeTheStringIsBuilt) {
  auto board = Blackboard::create();
  ScriptLimits limits;
  limits.max_string_length = 8;
  EXPECT_EQ(Script::compile("s := 'abcd'; s .. s").run(*board, nullptr, limits), Value("abcdabcd"));
  EXPECT_EQ(limitErrorOf("s .. s .. 1", *board, limits).find("script 's .. s .. 1': column 8: "),
            0u);
  for (const char* code : {"s .. s .. 1", "s + s + 'x'", "s += s; s += 'x'"}) {
    const std::string message = limitErrorOf(code, *board, limits);
    EXPECT_TRUE(contains(message, "a string of 9 bytes would exceed max_string_length = 8"))
        << code << ": " << message;
  }
  // The failing '+=' did not store; the one before it did.
  EXPECT_EQ(board->get("s"), Value("abcdabcd"));
}

TEST(ScriptLimits, AllocatedBytesCountEveryStringOneRunCopies) {
  auto board = Blackboard::create();
  board->set("big", Value(std::string(60, 'a')));
  ScriptLimits limits;
  limits.max_allocated_bytes = 100;
  EXPECT_EQ(limitErrorOf("big", *board, limits), "");
  // Each run has its own budget: two runs of 60 bytes pass, one run of 120 does not.
  EXPECT_EQ(limitErrorOf("big", *board, limits), "");
  const std::string message = limitErrorOf("big; big", *board, limits);
  EXPECT_TRUE(contains(message,
                       "column 6: script limit reached: a string of 60 bytes would take "
                       "the run past max_allocated_bytes = 100"))
      << message;
  EXPECT_TRUE(contains(limitErrorOf("x := '" + std::string(101, 'b') + "'", *board, limits),
                       "max_allocated_bytes = 100"));
}

TEST(ScriptLimits, StepsCountEveryNodeEvaluation) {
  auto board = Blackboard::create();
  ScriptLimits limits;
  limits.max_steps = 5;
  EXPECT_EQ(Script::compile("1 + 2 * 3").run(*board, nullptr, limits), Value(7.0));  // 5 steps
  const std::string message = limitErrorOf("1 + 2 * 3 - 4", *board, limits);
  EXPECT_TRUE(contains(message, "script limit reached: more than max_steps = 5 evaluation steps"))
      << message;
  // An untaken ?: branch costs nothing.
  EXPECT_EQ(Script::compile("1 ? 2 : 3 + 4 + 5").run(*board, nullptr, limits), Value(2));
}

TEST(ScriptLimits, LimitErrorsAreRuntimeErrors) {
  auto board = Blackboard::create();
  ScriptLimits limits;
  limits.max_steps = 1;
  EXPECT_THROW(Script::compile("1 + 1").run(*board, nullptr, limits), RuntimeError);
}

TEST(ScriptLimits, DoublingStringStopsAtTheDefaultLength) {
  auto board = Blackboard::create();
  std::string code = "s := 'x'; ";
  for (int i = 0; i < 40; ++i)
    code += "s += ";
  code += "'x'";
  const std::string message = limitErrorOf(code, *board, ScriptLimits{});
  EXPECT_TRUE(contains(message, "would exceed max_string_length = 1048576")) << message.size();
  EXPECT_LE(board->get("s").asStringUnchecked().size(), std::size_t{1} << 20);
}

// A size from /proc/self/status in bytes: VmRSS (resident now) or VmHWM (the peak since
// resetPeakResident()).
std::size_t statusBytes(const std::string& name) {
  std::ifstream status("/proc/self/status");
  std::string field;
  while (status >> field) {
    if (field == name + ":") {
      std::size_t kilobytes = 0;
      status >> kilobytes;
      return kilobytes * 1024;
    }
  }
  return 0;
}

// Writing 5 to clear_refs sets the peak back to the current resident size (Linux >= 4.0).
bool resetPeakResident() {
  std::ofstream clear_refs("/proc/self/clear_refs");
  clear_refs << "5";
  clear_refs.flush();
  return static_cast<bool>(clear_refs);
}

// Found by fuzzing: every '+=' of the chain doubles s, so without limits this 257-byte tree
// ran 22 s and then threw std::bad_alloc.
constexpr char kDoublingTree[] =
    R"(<root BTCPP_format="4"><BehaviorTree ID="Main"><Script code="s:='x'; )"
    "s += s += s += s += s += s += s += s += s += s += s += s += s += s += s += s += "
    "s += s += s += s += s += s += s += s += s += s += s += s += s += s += s += s += "
    R"('x'"/></BehaviorTree></root>)";
static_assert(sizeof(kDoublingTree) - 1 == 257, "the tree the fuzzer found");

TEST(ScriptLimits, DoublingTreeFailsItsNodeFastAndWithinMemory) {
  Factory factory;
  Tree tree = factory.createTreeFromText(kDoublingTree);
  ASSERT_TRUE(resetPeakResident());
  const std::size_t resident_before = statusBytes("VmRSS");
  const auto start = std::chrono::steady_clock::now();
  std::string message;
  try {
    tree.tickWhileRunning();
  } catch (const NodeExecutionError& error) {
    message = error.what();
  }
  const auto elapsed = std::chrono::steady_clock::now() - start;
  const std::size_t peak = statusBytes("VmHWM");
  const double elapsed_ms = std::chrono::duration<double, std::milli>(elapsed).count();
  std::cout << "doubling tree: failed after " << elapsed_ms << " ms; peak resident "
            << static_cast<double>(peak) / (1 << 20) << " MiB, "
            << static_cast<double>(peak - resident_before) / (1 << 20)
            << " MiB above the resident size before the run\n";
  EXPECT_EQ(message.find("node 'Script' [Script] at <text>:1: script "), 0u) << message;
  EXPECT_TRUE(contains(message,
                       "script limit reached: a string of 2097152 bytes would exceed "
                       "max_string_length = 1048576"))
      << message;
  // Its time (the issue's 100 ms) is measured by bench/executive_bench.cpp.
  // What the run adds: under AddressSanitizer the process starts larger, and freed memory
  // stays resident in its quarantine.
  ASSERT_GE(peak, resident_before);
  EXPECT_GT(resident_before, 0u);
  EXPECT_LT(peak - resident_before, std::size_t{100} << 20);
}

TEST(ScriptLimits, TreesTakeTheFactoryLimitsAndKeepTheirOwn) {
  Factory factory;
  ScriptLimits limits;
  limits.max_steps = 4;
  factory.setScriptLimits(limits);
  const std::string xml =
      R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
           <Sequence>
             <Script code="a := 1 + 2"/>
             <ScriptCondition code="a + 1 + 1 == 5"/>
           </Sequence>
         </BehaviorTree></root>)";
  Tree tree = factory.createTreeFromText(xml);
  EXPECT_EQ(tree.context().scriptLimits().max_steps, 4u);
  try {
    tree.tickWhileRunning();
    ADD_FAILURE() << "the condition takes 7 steps, over the limit of 4";
  } catch (const NodeExecutionError& error) {
    EXPECT_TRUE(contains(error.what(), "[ScriptCondition] at <text>:4: ")) << error.what();
    EXPECT_TRUE(contains(error.what(), "max_steps = 4")) << error.what();
  }
  tree.context().setScriptLimits(ScriptLimits{});
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::kSuccess);
}

TEST(ScriptLimits, ConditionAttributesUseTheTreeLimits) {
  Factory factory;
  ScriptLimits limits;
  limits.max_string_length = 4;
  factory.setScriptLimits(limits);
  Tree tree = factory.createTreeFromText(
      R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
           <AlwaysSuccess _onSuccess="s := 'abc' .. 'de'"/>
         </BehaviorTree></root>)");
  try {
    tree.tickWhileRunning();
    ADD_FAILURE() << "a 5-byte string is over the limit of 4";
  } catch (const NodeExecutionError& error) {
    EXPECT_TRUE(contains(error.what(), "[AlwaysSuccess] at <text>:2: ")) << error.what();
    EXPECT_TRUE(contains(error.what(), "max_string_length = 4")) << error.what();
  }
}

}  // namespace
}  // namespace tactex::bt
