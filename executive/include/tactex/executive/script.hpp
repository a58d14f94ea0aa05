// The BehaviorTree.CPP 4 script language, compiled once and evaluated against a blackboard.
//
//   statements    a := 1; b = a * 2; msg := 'n=' .. b
//   assignment    :=  (creates)  =  (entry must exist)  +=  -=  *=  /=
//   operators     ?:  ||  &&  |  ^  &  == != < <= > >= (chainable)  + -  ..  * /  - ! ~
//   literals      42  0x2A  2.5  1e-3  'text'  true  false
//
// The value of a script is the value of its last statement.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "tactex/executive/convert.hpp"
#include "tactex/executive/value.hpp"

namespace tactex::bt {

class Blackboard;

namespace detail {
class ScriptProgram;
}

class Script {
 public:
  Script() = default;
  // Throws ScriptSyntaxError (with the 1-based column) when the code does not parse.
  static Script compile(std::string_view code);

  // Runs the statements in order. Throws RuntimeError for an undefined variable, '=' on a
  // missing entry, or an operation the operand types do not allow. The compiled program caches
  // blackboard entries, so one Script must not run on two threads at once.
  Value run(Blackboard& blackboard, const EnumTable* enums = nullptr) const;

  // The truth of a script result as conditions see it (BehaviorTree.CPP's rules): integers
  // must be 0 or 1, reals must not be negative, strings and empty values are errors.
  static bool truthy(const Value& result);

  [[nodiscard]] bool empty() const { return program_ == nullptr; }
  [[nodiscard]] const std::string& source() const;

 private:
  std::shared_ptr<detail::ScriptProgram> program_;
};

}  // namespace tactex::bt
