// JSON string literals for the loggers and the CLI: quotes, escapes, and valid UTF-8 (a byte
// that is not part of a well-formed sequence becomes U+FFFD).
#pragma once

#include <string>
#include <string_view>

namespace tactex::bt {

void appendJsonString(std::string& out, std::string_view text);
std::string jsonQuote(std::string_view text);

}  // namespace tactex::bt
