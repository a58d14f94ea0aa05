#include "tactex/estimation/scoring/acquisition_policy.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "policies/builtin_policies.hpp"

namespace tactex::estimation {
namespace {

bool selects(const PolicyManifest& manifest, const std::string& name_or_alias) {
  return manifest.name == name_or_alias ||
         std::find(manifest.aliases.begin(), manifest.aliases.end(), name_or_alias) !=
             manifest.aliases.end();
}

}  // namespace

PolicyRegistry::PolicyRegistry() {
  detail::registerBuiltinPolicies(*this);
}

PolicyRegistry& acquisitionPolicies() {
  static PolicyRegistry registry;
  return registry;
}

void PolicyRegistry::registerBuilder(PolicyManifest manifest, PolicyBuilder builder) {
  if (manifest.name.empty()) throw std::logic_error("PolicyRegistry: a policy needs a name");
  if (!builder) {
    throw std::logic_error("PolicyRegistry: policy '" + manifest.name + "' has no builder");
  }
  const std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> taken = manifest.aliases;
  taken.push_back(manifest.name);
  for (const std::string& name : taken) {
    if (find(name) != nullptr) {
      throw std::logic_error("PolicyRegistry: '" + name + "' is already registered");
    }
  }
  entries_.push_back({std::move(manifest), std::move(builder)});
  ++generation_;
}

bool PolicyRegistry::unregisterPolicy(const std::string& name) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = std::find_if(entries_.begin(), entries_.end(),
                               [&](const Entry& entry) { return entry.manifest.name == name; });
  if (it == entries_.end()) return false;
  entries_.erase(it);
  ++generation_;
  return true;
}

const PolicyRegistry::Entry* PolicyRegistry::find(const std::string& name_or_alias) const {
  for (const Entry& entry : entries_) {
    if (selects(entry.manifest, name_or_alias)) return &entry;
  }
  return nullptr;
}

bool PolicyRegistry::contains(const std::string& name_or_alias) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return find(name_or_alias) != nullptr;
}

std::vector<std::string> PolicyRegistry::names() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> result;
  for (const Entry& entry : entries_)
    result.push_back(entry.manifest.name);
  return result;
}

std::vector<std::string> PolicyRegistry::acceptedNames() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> result;
  for (const Entry& entry : entries_) {
    result.push_back(entry.manifest.name);
    result.insert(result.end(), entry.manifest.aliases.begin(), entry.manifest.aliases.end());
  }
  return result;
}

std::vector<PolicyManifest> PolicyRegistry::manifests() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::vector<PolicyManifest> result;
  for (const Entry& entry : entries_)
    result.push_back(entry.manifest);
  return result;
}

std::uint64_t PolicyRegistry::generation() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return generation_;
}

std::string PolicyRegistry::canonicalName(const std::string& name_or_alias) const {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (const Entry* entry = find(name_or_alias)) return entry->manifest.name;
  }
  // The settings' own check words the refusal, with the names registered now.
  AcquisitionSettings probe;
  AcquisitionSettings::parameters().set(probe, "policy", name_or_alias);
  throw robot::InvalidParameter("AcquisitionSettings.policy = '" + name_or_alias +
                                "', no longer registered");
}

std::unique_ptr<AcquisitionPolicy> PolicyRegistry::create(
    const AcquisitionSettings& settings) const {
  settings.validate();
  PolicyBuilder builder;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (const Entry* entry = find(settings.policy)) builder = entry->builder;
  }
  if (!builder) {
    throw robot::InvalidParameter("AcquisitionSettings.policy = '" + settings.policy +
                                  "', no longer registered");
  }
  std::unique_ptr<AcquisitionPolicy> policy = builder(settings);
  if (!policy) {
    throw std::logic_error("PolicyRegistry: the builder of '" + settings.policy +
                           "' returned no policy");
  }
  return policy;
}

}  // namespace tactex::estimation
