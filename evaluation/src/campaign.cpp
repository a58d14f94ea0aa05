// EVALUATION code: the mission list of a campaign (see the header).
#include "tactex/evaluation/campaign.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

namespace tactex::evaluation {
namespace {

constexpr int kPaperGrasps = 72;
constexpr std::uint64_t kCanonicalCount = 15;

// FNV-1a, 64 bits: stable across compilers and machines, unlike std::hash.
std::uint64_t fnv1a(const std::string& text, std::uint64_t hash = 0xcbf29ce484222325ULL) {
  for (const unsigned char c : text) {
    hash ^= c;
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

// splitmix64's finalizer: spreads nearby inputs over the whole range.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::string hex16(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

std::string readWhole(const std::filesystem::path& path, const char* what = "tree file") {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error(std::string("cannot read ") + what + " '" + path.string() + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void digestInto(const std::filesystem::path& path, std::set<std::filesystem::path>& seen,
                std::uint64_t& hash) {
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(path);
  if (!seen.insert(canonical).second) return;  // an include cycle is the loader's to report
  const std::string xml = readWhole(canonical);
  hash = fnv1a(xml, hash);
  static const std::regex include("<include\\s+path\\s*=\\s*\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), include);
       it != std::sregex_iterator(); ++it) {
    digestInto(canonical.parent_path() / (*it)[1].str(), seen, hash);
  }
}

void requireNoiseList(const char* name, const std::vector<double>& values) {
  if (values.empty()) throw std::invalid_argument(std::string(name) + ": empty list");
  std::set<double> seen;
  for (const double value : values) {
    if (!std::isfinite(value) || value < 0.0) {
      throw std::invalid_argument(std::string(name) + ": " + formatNumber(value) +
                                  ", expected finite levels >= 0 (m)");
    }
    if (!seen.insert(value).second) {
      throw std::invalid_argument(std::string(name) + ": " + formatNumber(value) +
                                  " appears twice");
    }
  }
}

const char* toString(TaskSource tasks) {
  return tasks == TaskSource::kCanonical ? "canonical" : "generated";
}

}  // namespace

const char* toString(StoppingProtocol protocol) {
  return protocol == StoppingProtocol::kPaper ? "paper" : "deployable";
}

StoppingProtocol parseStoppingProtocol(const std::string& text) {
  if (text == "paper") return StoppingProtocol::kPaper;
  if (text == "deployable") return StoppingProtocol::kDeployable;
  throw std::invalid_argument("unknown protocol '" + text + "', expected paper or deployable");
}

void CampaignConfig::validate() const {
  if (policies.empty()) throw std::invalid_argument("policies: none given");
  static const std::regex name_pattern("[A-Za-z0-9_.:-]+");
  std::set<std::string> names;
  for (const CampaignPolicy& policy : policies) {
    if (!std::regex_match(policy.name, name_pattern)) {
      throw std::invalid_argument("policy name '" + policy.name +
                                  "': expected letters, digits and _ . : - only");
    }
    if (!names.insert(policy.name).second) {
      throw std::invalid_argument("policy '" + policy.name + "' is named twice");
    }
    if (!std::filesystem::is_regular_file(policy.tree_path)) {
      throw std::invalid_argument("policy " + policy.name + ": tree file '" + policy.tree_path +
                                  "' does not exist");
    }
  }
  if (objects.empty()) throw std::invalid_argument("objects: none given");
  std::set<std::uint64_t> seen;
  for (const std::uint64_t object : objects) {
    if (tasks == TaskSource::kCanonical && object >= kCanonicalCount) {
      throw std::invalid_argument("object " + std::to_string(object) +
                                  ": the canonical objects are 0..14");
    }
    if (!seen.insert(object).second) {
      throw std::invalid_argument("object " + std::to_string(object) + " appears twice");
    }
  }
  if (grasps < 1 || grasps > kPaperGrasps) {
    throw std::invalid_argument("grasps = " + std::to_string(grasps) + ", expected 1..72");
  }
  requireNoiseList("depth noise", depth_noise);
  requireNoiseList("cloud noise", cloud_noise);
  if (!(slip >= 0.0 && slip < 1.0)) {
    throw std::invalid_argument("slip = " + formatNumber(slip) + ", expected in [0, 1)");
  }
  if (budget < 1) {
    throw std::invalid_argument("budget = " + std::to_string(budget) + ", expected >= 1");
  }
  if (!(mission_timeout >= 0.0) || !std::isfinite(mission_timeout)) {
    throw std::invalid_argument("mission timeout = " + formatNumber(mission_timeout) +
                                " s, expected >= 0 (0: none)");
  }
  if (!(success_error > 0.0) || !std::isfinite(success_error)) {
    throw std::invalid_argument("success error = " + formatNumber(success_error) +
                                " m, expected > 0");
  }
}

std::vector<std::pair<std::string, std::string>> CampaignConfig::fields() const {
  validate();
  std::vector<std::pair<std::string, std::string>> out;
  out.emplace_back("format", "tactex campaign 1");
  std::string names;
  for (const CampaignPolicy& policy : policies)
    names += (names.empty() ? "" : ",") + policy.name;
  out.emplace_back("policies", names);
  for (const CampaignPolicy& policy : policies) {
    out.emplace_back("tree " + policy.name, treeDigest(policy.tree_path));
  }
  out.emplace_back("tasks", toString(tasks));
  out.emplace_back("objects", formatIndexList(objects));
  out.emplace_back("grasps", std::to_string(grasps));
  out.emplace_back("sim", evaluation::toString(mode));
  out.emplace_back("noise_depth", formatNumberList(depth_noise));
  out.emplace_back("noise_cloud", formatNumberList(cloud_noise));
  out.emplace_back("slip", formatNumber(slip));
  out.emplace_back("protocol", evaluation::toString(protocol));
  out.emplace_back("seed", std::to_string(seed));
  out.emplace_back("budget", std::to_string(budget));
  out.emplace_back("mission_timeout", formatNumber(mission_timeout));
  out.emplace_back("success_error", formatNumber(success_error));
  if (!program.empty()) out.emplace_back("program", program);
  return out;
}

std::vector<int> spreadGrasps(int count) {
  if (count < 1 || count > kPaperGrasps) {
    throw std::invalid_argument("grasps = " + std::to_string(count) + ", expected 1..72");
  }
  std::vector<int> grasps;
  for (int k = 0; k < count; ++k)
    grasps.push_back(k * kPaperGrasps / count);
  return grasps;
}

std::uint64_t missionSeed(std::uint64_t campaign_seed, TaskSource tasks, std::uint64_t object,
                          int grasp, const std::string& policy, double depth_noise,
                          double cloud_noise) {
  std::ostringstream key;
  key << toString(tasks) << ' ' << object << " grasp " << grasp << " policy " << policy << " depth "
      << formatNumber(depth_noise) << " cloud " << formatNumber(cloud_noise);
  return mix(fnv1a(key.str()) ^ mix(campaign_seed)) >> 1;
}

std::vector<CampaignMission> campaignMissions(const CampaignConfig& config) {
  config.validate();
  std::vector<CampaignMission> missions;
  const std::vector<int> grasps = spreadGrasps(config.grasps);
  for (const std::uint64_t object : config.objects) {
    for (const int grasp : grasps) {
      for (const double depth : config.depth_noise) {
        for (const double cloud : config.cloud_noise) {
          for (int p = 0; p < static_cast<int>(config.policies.size()); ++p) {
            CampaignMission mission;
            mission.index = static_cast<int>(missions.size());
            mission.object = object;
            mission.grasp = grasp;
            mission.policy = p;
            mission.depth_noise = depth;
            mission.cloud_noise = cloud;
            mission.seed =
                missionSeed(config.seed, config.tasks, object, grasp,
                            config.policies[static_cast<std::size_t>(p)].name, depth, cloud);
            missions.push_back(mission);
          }
        }
      }
    }
  }
  return missions;
}

std::string Shard::text() const {
  return std::to_string(index) + "/" + std::to_string(count);
}

Shard parseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  Shard shard;
  const auto refuse = [&text] {
    return std::invalid_argument("shard '" + text + "': expected K/N with 1 <= K <= N");
  };
  if (slash == std::string::npos) throw refuse();
  const auto number = [&](const std::string& part, int& value) {
    auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (error != std::errc() || end != part.data() + part.size()) throw refuse();
  };
  number(text.substr(0, slash), shard.index);
  number(text.substr(slash + 1), shard.count);
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) throw refuse();
  return shard;
}

std::string treeDigest(const std::string& path) {
  std::set<std::filesystem::path> seen;
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  digestInto(path, seen, hash);
  return hex16(hash);
}

std::string fileDigest(const std::string& path) {
  return hex16(fnv1a(readWhole(path, "file")));
}

std::string formatIndexList(const std::vector<std::uint64_t>& values) {
  std::vector<std::uint64_t> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  std::ostringstream out;
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t j = i;
    while (j + 1 < sorted.size() && sorted[j + 1] == sorted[j] + 1)
      ++j;
    if (i > 0) out << ',';
    out << sorted[i];
    if (j > i) out << '-' << sorted[j];
    i = j + 1;
  }
  return out.str();
}

std::vector<std::uint64_t> parseIndexList(const std::string& text) {
  const auto refuse = [&text](const std::string& why) {
    return std::invalid_argument("list '" + text + "': " + why +
                                 " (expected numbers and ranges: 0-3,7)");
  };
  const auto number = [&](const std::string& part) {
    std::uint64_t value = 0;
    auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || error != std::errc() || end != part.data() + part.size()) {
      throw refuse("'" + part + "' is not a non-negative integer");
    }
    return value;
  };
  std::vector<std::uint64_t> values;
  std::set<std::uint64_t> seen;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const std::size_t dash = item.find('-');
    const std::uint64_t first = number(item.substr(0, dash));
    const std::uint64_t last = dash == std::string::npos ? first : number(item.substr(dash + 1));
    if (last < first) throw refuse("range '" + item + "' runs backwards");
    if (last - first >= 1000000) throw refuse("range '" + item + "' is too long");
    for (std::uint64_t v = first; v <= last; ++v) {
      if (!seen.insert(v).second) throw refuse(std::to_string(v) + " appears twice");
      values.push_back(v);
    }
  }
  if (values.empty()) throw refuse("empty");
  return values;
}

std::string formatNumber(double value) {
  char text[32];
  const auto [end, error] = std::to_chars(text, text + sizeof text, value);
  return error == std::errc() ? std::string(text, end) : std::string("nan");
}

std::string formatNumberList(const std::vector<double>& values) {
  std::string out;
  for (const double value : values)
    out += (out.empty() ? "" : ",") + formatNumber(value);
  return out;
}

std::vector<double> parseNumberList(const std::string& text, const std::string& what) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    double value = 0.0;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), value);
    if (item.empty() || error != std::errc() || end != item.data() + item.size()) {
      throw std::invalid_argument(what + " '" + text + "': '" + item + "' is not a number");
    }
    values.push_back(value);
  }
  if (values.empty()) throw std::invalid_argument(what + " '" + text + "': empty list");
  return values;
}

}  // namespace tactex::evaluation
