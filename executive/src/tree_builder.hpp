// Builds a Tree from the factory's registered node types and loaded tree definitions.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "tactex/executive/factory.hpp"
#include "tree_library.hpp"

namespace tactex::bt {

class TreeBuilder {
 public:
  explicit TreeBuilder(const Factory& factory);
  Tree build(const std::string& tree_id, Blackboard::Ptr root_blackboard);

 private:
  using Doc = detail::XmlDocument;
  using Element = detail::XmlElement;

  static std::string where(const Doc& doc, const Element& element);
  TreeNode* buildTreeBody(const detail::TreeDefinition& def, const Blackboard::Ptr& blackboard,
                          const std::string& instance_path, int depth);
  TreeNode* buildNode(const Doc& doc, const Element& element, const Blackboard::Ptr& blackboard,
                      const std::string& instance_path, int depth);
  TreeNode* buildSubtree(const Doc& doc, const Element& element,
                         const Blackboard::Ptr& parent_blackboard, const std::string& instance_path,
                         int depth);
  std::string nodeTypeOf(const Doc& doc, const Element& element);
  [[nodiscard]] std::string suggestion(const std::string& id) const;
  static void checkChildCount(const Doc& doc, const Element& element, const NodeManifest& manifest);
  void attachChildren(const Doc& doc, const Element& element, TreeNode& node,
                      const Blackboard::Ptr& blackboard, const std::string& instance_path,
                      int depth);
  std::vector<PortBinding> bindPorts(const Doc& doc, const Element& element,
                                     const NodeManifest& manifest, Blackboard& blackboard);
  Value parsePortLiteral(const Doc& doc, const Element& element, const PortInfo& port,
                         const std::string& text);
  static std::unique_ptr<NodeConditions> compileConditions(const Doc& doc, const Element& element);
  static void remapSubtreePort(Blackboard& blackboard, const std::string& port,
                               const std::string& value);
  void applySubtreeModel(const Doc& doc, const Element& element, const std::string& id,
                         Blackboard& blackboard, const std::vector<std::string>& remapped,
                         bool auto_remap);

  const Factory& factory_;
  Tree tree_;
  std::vector<std::string> ancestry_;  // tree IDs from the main tree down to the current one
  std::uint16_t next_uid_ = 0;
  std::size_t current_subtree_ = 0;  // index into the tree's subtree instances
};

}  // namespace tactex::bt
