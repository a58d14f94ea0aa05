// Acquisition policies: which orientation and which section of it to explore next, from the
// statistics of the fit scores. A policy is an AcquisitionPolicy registered by name in the
// process-wide PolicyRegistry; AcquisitionSettings::policy names the one to use.
//
// Built in: "ucb" (also "bo", paper eq. 5 and 6, weight lambda), "exploit", "explore" and
// "random". A new policy is a class in one file and one registration call:
//
//   class Greedy final : public AcquisitionPolicy {
//    public:
//     explicit Greedy(const AcquisitionSettings& settings);  // or a default constructor
//     PolicyChoice chooseOrientation(const Eigen::VectorXd& mean, const Eigen::VectorXd& stddev,
//                                    std::mt19937_64& rng) const override;
//     PolicyChoice chooseSection(const Eigen::VectorXd& mean, const Eigen::VectorXd& stddev,
//                                std::mt19937_64& rng) const override;
//   };
//   acquisitionPolicies().registerPolicy<Greedy>("greedy", "largest mean, no exploration");
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "tactex/estimation/scoring/acquisition_settings.hpp"

namespace tactex::estimation {

// What a policy chose among candidates: the index, and the value it ranked the choice by (the
// policy's own acquisition function; metres for scores weighted by a dimensionless lambda).
struct PolicyChoice {
  int index = -1;
  double value = 0.0;
};

class AcquisitionPolicy {
 public:
  virtual ~AcquisitionPolicy() = default;

  // The orientation to explore, from the mean and standard deviation of S_ori per orientation
  // (m; a higher mean is a better fit). The vectors are non-empty and of equal size; the
  // returned index lies within them. Every random draw comes from `rng`.
  [[nodiscard]] virtual PolicyChoice chooseOrientation(const Eigen::VectorXd& mean,
                                                       const Eigen::VectorXd& stddev,
                                                       std::mt19937_64& rng) const = 0;
  // The section to explore in that orientation, from the statistics of S_section per slab
  // (m; a lower mean is a likelier interference, which eq. 6 seeks). Same contract.
  [[nodiscard]] virtual PolicyChoice chooseSection(const Eigen::VectorXd& mean,
                                                   const Eigen::VectorXd& stddev,
                                                   std::mt19937_64& rng) const = 0;
};

// Index of the largest (primary(i), secondary(i)) pair over i in [0, n), compared
// lexicographically; the first index on full ties. The tie-breaking rule the built-in
// policies share.
template <typename Primary, typename Secondary>
[[nodiscard]] int argmaxLexicographic(Eigen::Index n, Primary primary, Secondary secondary) {
  int best = 0;
  for (int i = 1; i < n; ++i) {
    const double p = primary(i);
    const double q = primary(best);
    if (p > q || (p == q && secondary(i) > secondary(best))) best = i;
  }
  return best;
}

using PolicyBuilder =
    std::function<std::unique_ptr<AcquisitionPolicy>(const AcquisitionSettings& settings)>;

struct PolicyManifest {
  std::string name;
  std::string description;
  std::vector<std::string> aliases;  // further names that select the same policy
};

// The registered policies. Every member is safe to call from several threads.
class PolicyRegistry {
 public:
  PolicyRegistry(const PolicyRegistry&) = delete;
  PolicyRegistry& operator=(const PolicyRegistry&) = delete;

  // T derives from AcquisitionPolicy and is constructible from const AcquisitionSettings& or
  // by default. Throws std::logic_error when the name or an alias is already taken.
  template <typename T>
  void registerPolicy(std::string name, std::string description = {},
                      std::vector<std::string> aliases = {}) {
    static_assert(std::is_base_of_v<AcquisitionPolicy, T>,
                  "policies derive from AcquisitionPolicy");
    registerBuilder(PolicyManifest{std::move(name), std::move(description), std::move(aliases)},
                    [](const AcquisitionSettings& settings) -> std::unique_ptr<AcquisitionPolicy> {
                      if constexpr (std::is_constructible_v<T, const AcquisitionSettings&>) {
                        return std::make_unique<T>(settings);
                      } else {
                        return std::make_unique<T>();
                      }
                    });
  }
  // Throws std::logic_error for an empty name or builder, or a name or alias already taken.
  void registerBuilder(PolicyManifest manifest, PolicyBuilder builder);
  // Removes the policy called `name` (not an alias) with its aliases; false if there is none.
  bool unregisterPolicy(const std::string& name);

  [[nodiscard]] bool contains(const std::string& name_or_alias) const;
  // Policy names in registration order.
  [[nodiscard]] std::vector<std::string> names() const;
  // What AcquisitionSettings::policy accepts: each name followed by its aliases.
  [[nodiscard]] std::vector<std::string> acceptedNames() const;
  [[nodiscard]] std::vector<PolicyManifest> manifests() const;
  // Counts registrations and removals: a list of accepted names stays current while this
  // stays the same.
  [[nodiscard]] std::uint64_t generation() const;

  // The policy a name or alias selects. Throws robot::InvalidParameter listing the accepted
  // names for any other text.
  [[nodiscard]] std::string canonicalName(const std::string& name_or_alias) const;
  // The policy settings.policy names, built from `settings`. Throws robot::InvalidParameter
  // when the settings do not validate (AcquisitionSettings::validate).
  [[nodiscard]] std::unique_ptr<AcquisitionPolicy> create(
      const AcquisitionSettings& settings) const;

 private:
  friend PolicyRegistry& acquisitionPolicies();
  PolicyRegistry();  // with the built-in policies

  struct Entry {
    PolicyManifest manifest;
    PolicyBuilder builder;
  };
  [[nodiscard]] const Entry* find(const std::string& name_or_alias) const;  // mutex_ held

  mutable std::mutex mutex_;
  std::vector<Entry> entries_;
  std::uint64_t generation_ = 0;
};

// The process-wide registry, with the built-in policies registered on first use.
[[nodiscard]] PolicyRegistry& acquisitionPolicies();

}  // namespace tactex::estimation
