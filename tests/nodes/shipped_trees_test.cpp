// The shipped trees: each loads and builds against the registered mission nodes, the
// baselines differ from the main tree only in the policy they name, and the Groot2 model
// declares every node and port the trees use.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "tactex/executive/factory.hpp"
#include "tactex/nodes/register_insertion_nodes.hpp"

namespace tactex {
namespace {

const std::filesystem::path kTrees = std::filesystem::path(TACTEX_SOURCE_DIR) / "trees";

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::filesystem::path> mainTrees() {
  return {kTrees / "insert_unknown_object.xml", kTrees / "baselines/random.xml",
          kTrees / "baselines/exploit_only.xml", kTrees / "baselines/explore_only.xml"};
}

// The tree's text without comments, include prefixes and the policy's value.
std::string withoutPolicy(const std::string& xml) {
  std::string text = std::regex_replace(xml, std::regex("<!--[\\s\\S]*?-->"), "");
  text = std::regex_replace(text, std::regex("path=\"(\\.\\./)+"), "path=\"");
  return std::regex_replace(text, std::regex("policy=\"[a-z_]+\""), "policy=\"?\"");
}

TEST(ShippedTrees, EveryMainTreeBuildsWithTheMissionNodes) {
  nodes::MissionContext context;  // built, never ticked: nothing reaches the robot
  for (const auto& path : mainTrees()) {
    bt::Factory factory;
    nodes::registerInsertionNodes(factory, context);
    EXPECT_NO_THROW({ bt::Tree tree = factory.createTreeFromFile(path.string()); }) << path;
  }
}

TEST(ShippedTrees, BaselinesDifferFromTheMainTreeOnlyInThePolicy) {
  const std::string main_tree = withoutPolicy(readFile(mainTrees()[0]));
  const std::regex policy("policy=\"([a-z_]+)\"");
  std::set<std::string> policies;
  for (const auto& path : mainTrees()) {
    const std::string xml = readFile(path);
    std::smatch match;
    ASSERT_TRUE(std::regex_search(xml, match, policy)) << path;
    policies.insert(match[1]);
    if (path == mainTrees()[0]) continue;
    EXPECT_EQ(withoutPolicy(xml), main_tree) << path;
  }
  EXPECT_EQ(policies, (std::set<std::string>{"ucb", "random", "exploit", "explore"}));
}

TEST(ShippedTrees, TheGrootModelDeclaresEveryNodeAndPortTheTreesUse) {
  nodes::MissionContext context;
  bt::Factory factory;
  nodes::registerInsertionNodes(factory, context);
  const std::string model = factory.treeNodesModelXml();
  const std::regex element("<([A-Z][A-Za-z]+)((\\s+[a-z_]+=\"[^\"]*\")*)\\s*/?>");
  const std::regex attribute("([a-z_]+)=\"");
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kTrees)) {
    if (entry.path().extension() != ".xml") continue;
    const std::string xml = readFile(entry.path());
    for (auto it = std::sregex_iterator(xml.begin(), xml.end(), element);
         it != std::sregex_iterator(); ++it) {
      const std::string id = (*it)[1];
      const auto& manifests = factory.manifests();
      if (manifests.count(id) == 0 || manifests.at(id).builtin) continue;
      ASSERT_NE(model.find("ID=\"" + id + "\""), std::string::npos) << id;
      const std::string attributes = (*it)[2];
      for (auto a = std::sregex_iterator(attributes.begin(), attributes.end(), attribute);
           a != std::sregex_iterator(); ++a) {
        const std::string port = (*a)[1];
        const auto& ports = manifests.at(id).ports;
        const bool declared = std::any_of(ports.begin(), ports.end(),
                                          [&](const bt::PortInfo& p) { return p.name == port; });
        EXPECT_TRUE(declared) << entry.path() << ": " << id << " has no port '" << port << "'";
        EXPECT_NE(model.find("name=\"" + port + "\""), std::string::npos) << port;
      }
    }
  }
}

TEST(ShippedTrees, EveryInsertionNodeIsRegistered) {
  nodes::MissionContext context;
  bt::Factory factory;
  nodes::registerInsertionNodes(factory, context);
  for (const std::string& id : nodes::insertionNodeIds()) {
    EXPECT_EQ(factory.manifests().count(id), 1U) << id;
  }
}

}  // namespace
}  // namespace tactex
