// EVALUATION code: the paper's stopping rule as a condition node. TrulyFits succeeds when the
// true insertion error of the belief's best orientation is below a bound: the oracle stop the
// paper counted exploration steps with (DESIGN.md, "Stopping"). It reads the simulator's truth,
// so only the campaign's paper protocol registers it; the shipped trees, `tactex run` and the
// robot side never do, and a deployable tree that names it does not load. max_error defaults
// to robot::kInsertionTolerance, the margin the tasks' holes were made unique with.
//
//   <TrulyFits scores="{scores}"/>   in place of FitLikely
#pragma once

#include <string>
#include <vector>

#include "tactex/evaluation/mission_truth.hpp"
#include "tactex/executive/factory.hpp"
#include "tactex/nodes/mission_context.hpp"

namespace tactex::evaluation {

// Registers TrulyFits judging with `truth`; its notes go to `log`. Both must outlive every
// tree built from `factory`.
void registerPaperProtocolNodes(bt::Factory& factory, const MissionTruth& truth,
                                nodes::MissionLog& log);

// Registers the same IDs and ports with no truth behind them, to load and check trees that use
// them; such a node throws bt::RuntimeError when ticked.
void declarePaperProtocolNodes(bt::Factory& factory);

// The IDs both register.
[[nodiscard]] const std::vector<std::string>& paperProtocolNodeIds();

}  // namespace tactex::evaluation
