// One call registers every insertion node with a factory, beside the integrator's own nodes.
// The nodes keep a reference to `context`, which must outlive every tree built from them.
//
//   Grasp, ExploreSection                 take the object, roll one section (grasp_nodes)
//   UpdateBelief, ScoreOrientations,      the shape belief, the fit scores, the next section,
//   SelectSection, FitLikely              the stopping condition (belief_nodes)
//   PlanReorientation,                    turn the object in hand (reorientation_nodes)
//   ReorientWithSurfacePress
//   PlanApproach, CheckClearance, Insert  into the hole (insertion_nodes)
#pragma once

#include <string>
#include <vector>

#include "tactex/executive/factory.hpp"
#include "tactex/nodes/mission_context.hpp"

namespace tactex::nodes {

void registerInsertionNodes(bt::Factory& factory, MissionContext& context);

// The IDs registerInsertionNodes registers, in the order above.
[[nodiscard]] const std::vector<std::string>& insertionNodeIds();

}  // namespace tactex::nodes
