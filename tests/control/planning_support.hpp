// Test setup: a plan the test needs to exist. A failed solve throws with the planner's reason,
// so the test stops there and says why.
#pragma once

#include <stdexcept>

#include "tactex/control/reorientation_planner.hpp"

namespace tactex::control::testing {

inline ReorientationPlan planOrThrow(const ReorientationPlanner& planner,
                                     const ReorientationRequest& request,
                                     const ReorientationPlan* warm_start = nullptr) {
  ReorientationPlanOutcome outcome = planner.plan(request, warm_start);
  if (!outcome.plan) throw std::runtime_error(outcome.reason);
  return *outcome.plan;
}

}  // namespace tactex::control::testing
