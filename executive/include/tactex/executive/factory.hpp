// Registers node types and XML trees, and builds Tree instances from them.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "tactex/executive/blackboard.hpp"
#include "tactex/executive/ports.hpp"
#include "tactex/executive/tree.hpp"
#include "tactex/executive/tree_node.hpp"

namespace tactex::bt {

struct NodeManifest {
  std::string id;
  NodeKind kind = NodeKind::kAction;
  PortList ports;
  std::string description;
  bool builtin = false;
};

using NodeBuilder = std::function<std::unique_ptr<TreeNode>(const std::string& name, NodeConfig)>;
using SimpleTick = std::function<NodeStatus(TreeNode& self)>;

namespace detail {
struct TreeLibrary;  // the parsed XML documents
template <typename T, typename = void>
struct HasProvidedPorts : std::false_type {};
template <typename T>
struct HasProvidedPorts<T, std::void_t<decltype(T::providedPorts())>> : std::true_type {};
template <typename T>
constexpr NodeKind kindOf() {
  if constexpr (std::is_base_of_v<ControlNode, T>) return NodeKind::kControl;
  if constexpr (std::is_base_of_v<DecoratorNode, T>) return NodeKind::kDecorator;
  if constexpr (std::is_base_of_v<ConditionNode, T>) return NodeKind::kCondition;
  return NodeKind::kAction;
}
}  // namespace detail

// The entry point a plugin library exports (extern "C").
using PluginEntryPoint = void (*)(class Factory&);
inline constexpr const char* kPluginEntryPoint = "tactex_register_nodes";

class Factory {
 public:
  Factory();  // with every built-in node registered
  Factory(const Factory&) = delete;
  Factory& operator=(const Factory&) = delete;
  ~Factory();

  // T derives from a node base class, has a constructor (const std::string&, NodeConfig) and,
  // if it has ports, a static PortList providedPorts().
  template <typename T>
  void registerNodeType(const std::string& id, std::string description = {}) {
    static_assert(std::is_base_of_v<TreeNode, T>, "node types derive from TreeNode");
    PortList ports;
    if constexpr (detail::HasProvidedPorts<T>::value) ports = T::providedPorts();
    registerBuilder(NodeManifest{id, detail::kindOf<T>(), std::move(ports), std::move(description)},
                    [](const std::string& name, NodeConfig config) -> std::unique_ptr<TreeNode> {
                      return std::make_unique<T>(name, std::move(config));
                    });
  }
  void registerBuilder(NodeManifest manifest, NodeBuilder builder);
  // A synchronous action or condition from a function; returning RUNNING is an error.
  void registerSimpleAction(const std::string& id, SimpleTick tick, PortList ports = {});
  void registerSimpleCondition(const std::string& id, SimpleTick tick, PortList ports = {});
  void unregisterNodeType(const std::string& id);
  // Loads a shared library and calls its tactex_register_nodes(Factory&).
  void loadPlugin(const std::string& path);

  // A name that scripts and enum-typed ports understand as an integer.
  void registerScriptingEnum(const std::string& name, std::int64_t value);

  // The limits of one script run (string length, bytes, steps) in every tree built from now
  // on; a tree's own can be changed afterwards through Tree::context().
  void setScriptLimits(const ScriptLimits& limits) { script_limits_ = limits; }
  [[nodiscard]] const ScriptLimits& scriptLimits() const { return script_limits_; }

  // Reads every <BehaviorTree> of a file (and of the files it includes).
  void registerTreesFromFile(const std::string& path);
  void registerTreesFromText(const std::string& xml, const std::string& origin = "<text>");
  void clearRegisteredTrees();
  [[nodiscard]] std::vector<std::string> registeredTrees() const;
  // main_tree_to_execute of the first document loaded, else the only tree; throws if neither.
  [[nodiscard]] std::string mainTreeId() const;

  [[nodiscard]] Tree createTree(const std::string& tree_id, Blackboard::Ptr root = nullptr) const;
  [[nodiscard]] Tree createMainTree(Blackboard::Ptr root = nullptr) const;
  // Replaces the registered trees with the file's (and its includes') and builds its main tree.
  Tree createTreeFromFile(const std::string& path, Blackboard::Ptr root = nullptr);
  Tree createTreeFromText(const std::string& xml, Blackboard::Ptr root = nullptr);

  [[nodiscard]] const std::map<std::string, NodeManifest>& manifests() const { return manifests_; }
  // The <TreeNodesModel> XML that Groot2 reads: every registered node type that is not built
  // in (or all, when include_builtins), with its ports.
  [[nodiscard]] std::string treeNodesModelXml(bool include_builtins = false) const;

 private:
  friend class TreeBuilder;
  std::map<std::string, NodeManifest> manifests_;
  std::map<std::string, NodeBuilder> builders_;
  std::shared_ptr<EnumTable> enums_;
  ScriptLimits script_limits_;
  std::unique_ptr<detail::TreeLibrary> library_;
  std::vector<void*> plugin_handles_;
};

}  // namespace tactex::bt
