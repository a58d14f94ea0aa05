#include "tactex/estimation/scoring/acquisition_settings.hpp"

#include <cstdint>
#include <list>
#include <mutex>
#include <vector>

#include "tactex/estimation/scoring/acquisition_policy.hpp"

namespace tactex::estimation {
namespace {

robot::ParameterList<AcquisitionSettings> listFor(const std::vector<std::string>& policies) {
  robot::ParameterList<AcquisitionSettings> list("AcquisitionSettings");
  list.choice("policy", &AcquisitionSettings::policy, policies,
              "acquisition policy: which orientation and section to explore next")
      .real("lambda", &AcquisitionSettings::lambda, "", robot::ValueRange::nonNegative(),
            "UCB weight on the fit score's standard deviation");
  return list;
}

}  // namespace

const robot::ParameterList<AcquisitionSettings>& AcquisitionSettings::parameters() {
  static std::mutex mutex;
  // A reference handed out stays valid: lists are only ever appended.
  static std::list<robot::ParameterList<AcquisitionSettings>> lists;
  static std::uint64_t listed_generation = 0;
  const PolicyRegistry& registry = acquisitionPolicies();
  const std::lock_guard<std::mutex> lock(mutex);
  const std::uint64_t generation = registry.generation();
  if (lists.empty() || generation != listed_generation) {
    lists.push_back(listFor(registry.acceptedNames()));
    listed_generation = generation;
  }
  return lists.back();
}

void AcquisitionSettings::validate() const {
  parameters().validate(*this);
}

}  // namespace tactex::estimation
