// Turns script text into a ScriptProgram. Private to the executive.
#pragma once

#include <memory>
#include <string_view>

#include "script_ast.hpp"

namespace tactex::bt::detail {

// Throws ScriptSyntaxError, and nothing else for any input, when code is not a valid script.
std::unique_ptr<ScriptProgram> parseScript(std::string_view code);

}  // namespace tactex::bt::detail
