// The BehaviorTree.CPP 4 script language, compiled once and evaluated against a blackboard.
//
//   statements    a := 1; b = a * 2; msg := 'n=' .. b
//   assignment    :=  (creates)  =  (entry must exist)  +=  -=  *=  /=
//   operators     ?:  ||  &&  |  ^  &  == != < <= > >= (chainable)  + -  ..  * /  - ! ~
//   literals      42  0x2A  2.5  1e-3  'text'  true  false
//
// The value of a script is the value of its last statement.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "tactex/executive/convert.hpp"
#include "tactex/executive/value.hpp"

namespace tactex::bt {

class Blackboard;

// Bounds on one evaluation of a script, so that a hostile or mistaken script (a chain of
// 's += s' doubles a string per step) fails its node instead of exhausting memory or time.
// The defaults are far above what a tree needs; an integrator sets others on the Factory
// (every tree it builds copies them) or on one tree's TreeContext. A script that exceeds one
// throws ScriptLimitError, which names the limit and its value.
struct ScriptLimits {
  // Bytes in one string that a script builds with '..', '+' or '+='.
  std::size_t max_string_length = std::size_t{1} << 20;  // 1 MiB
  // Bytes of string values one evaluation creates or copies (literals, entries it reads,
  // results), freed or not: it bounds the memory and the copying time of one run.
  std::size_t max_allocated_bytes = std::size_t{16} << 20;  // 16 MiB
  // Operator, literal and name evaluations in one run. Scripts have no loops, so this only
  // bounds very long scripts.
  std::uint64_t max_steps = 1'000'000;
};

namespace detail {
class ScriptProgram;
}

class Script {
 public:
  Script() = default;
  // Throws ScriptSyntaxError (with the 1-based column) when the code does not parse.
  static Script compile(std::string_view code);

  // Runs the statements in order. Throws RuntimeError for an undefined variable, '=' on a
  // missing entry, or an operation the operand types do not allow, and ScriptLimitError when
  // the run exceeds one of limits. The compiled program caches blackboard entries, so one
  // Script must not run on two threads at once.
  Value run(Blackboard& blackboard, const EnumTable* enums = nullptr,
            const ScriptLimits& limits = ScriptLimits{}) const;

  // The truth of a script result as conditions see it (BehaviorTree.CPP's rules): integers
  // must be 0 or 1, reals must not be negative, strings and empty values are errors.
  static bool truthy(const Value& result);

  [[nodiscard]] bool empty() const { return program_ == nullptr; }
  [[nodiscard]] const std::string& source() const;

 private:
  std::shared_ptr<detail::ScriptProgram> program_;
};

}  // namespace tactex::bt
