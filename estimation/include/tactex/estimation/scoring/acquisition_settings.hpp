// Which acquisition policy explores next, and its weight: what a user sets from a tree or a
// command line (acquisition_policy.hpp for the policies, acquisition.hpp for their use).
#pragma once

#include <string>

#include "tactex/robot/parameter_list.hpp"

namespace tactex::estimation {

struct AcquisitionSettings {
  // A name or alias in acquisitionPolicies(): "ucb" (or "bo"), "exploit", "explore",
  // "random", or one registered since.
  std::string policy = "ucb";
  // UCB's weight on the standard deviation (eq. 5 and 6). The scores are in metres, so it is
  // dimensionless; finite and >= 0. README "Tuning and comparing exploration policies" for
  // how the default was chosen.
  double lambda = 1.0;

  // Both fields with their ranges and meaning. The policy's choices are the names registered
  // when it is called: each registration makes a new list (earlier ones stay valid).
  static const robot::ParameterList<AcquisitionSettings>& parameters();
  // Throws robot::InvalidParameter for an unregistered policy or a lambda out of range.
  void validate() const;
};

}  // namespace tactex::estimation
