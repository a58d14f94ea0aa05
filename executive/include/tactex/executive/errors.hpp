// Exceptions the executive throws. Every message names where the problem is (file and line,
// node and port, or the value and what was expected) so that a task author can fix the tree.
#pragma once

#include <stdexcept>
#include <string>

namespace tactex::bt {

// Base of everything the executive throws.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The tree cannot be built: malformed XML, unknown node, bad port, bad script...
class LoadError : public Error {
 public:
  using Error::Error;
};

// A script does not parse. column() is 1-based within the script text.
class ScriptSyntaxError : public Error {
 public:
  ScriptSyntaxError(const std::string& message, int column)
      : Error(message + " (column " + std::to_string(column) + ")"), column_(column) {}
  [[nodiscard]] int column() const { return column_; }

 private:
  int column_;
};

// Something went wrong while ticking: a script error, a type conversion, a node's own failure
// to run (as opposed to returning FAILURE).
class RuntimeError : public Error {
 public:
  using Error::Error;
};

// A script run went past one of its ScriptLimits; the message names the limit and its value.
class ScriptLimitError : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

// An exception raised while a node ticked, with the node named (innermost node only: outer
// nodes pass it through unchanged).
class NodeExecutionError : public RuntimeError {
 public:
  using RuntimeError::RuntimeError;
};

}  // namespace tactex::bt
