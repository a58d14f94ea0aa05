// JSON text for the CLI's one-line results.
#pragma once

#include <string>

#include "tactex/executive/blackboard.hpp"
#include "tactex/executive/value.hpp"

namespace tactex::cli {

// Numbers as numbers, bools as true/false, empty as null, everything else as its text.
std::string jsonValue(const bt::Value& value);
// {"key":value,...} for the entries of one blackboard, sorted by key.
std::string jsonBlackboard(bt::Blackboard& blackboard);

}  // namespace tactex::cli
