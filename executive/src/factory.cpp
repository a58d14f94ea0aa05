#include "tactex/executive/factory.hpp"

#include <dlfcn.h>

#include "builtin_nodes.hpp"
#include "tactex/executive/errors.hpp"
#include "tree_builder.hpp"
#include "tree_library.hpp"

namespace tactex::bt {
namespace {

// A synchronous node made from a function.
template <typename Base>
class SimpleNode : public Base {
 public:
  SimpleNode(const std::string& name, NodeConfig config, SimpleTick tick)
      : Base(name, std::move(config)), tick_(std::move(tick)) {}

 private:
  NodeStatus tick() override {
    const NodeStatus s = tick_(*this);
    if (s == NodeStatus::kRunning || s == NodeStatus::kIdle) {
      throw NodeExecutionError("simple node " + this->describe() + " returned " +
                               std::string(toString(s)) + "; it must return SUCCESS or FAILURE" +
                               " (write a StatefulActionNode for work that takes several ticks)");
    }
    return s;
  }
  SimpleTick tick_;
};

}  // namespace

Factory::Factory()
    : enums_(std::make_shared<EnumTable>()), library_(std::make_unique<detail::TreeLibrary>()) {
  detail::registerBuiltinNodes(*this);
}

Factory::~Factory() {
  // Node code may live in a plugin: nothing built from it may outlive the library, so plugins
  // stay loaded for the life of the process (as dlopen users usually do).
}

void Factory::registerBuilder(NodeManifest manifest, NodeBuilder builder) {
  if (manifest.id.empty()) throw LoadError("cannot register a node type with an empty ID");
  if (manifests_.count(manifest.id) != 0) {
    throw LoadError("node type '" + manifest.id + "' is already registered");
  }
  for (std::size_t i = 0; i < manifest.ports.size(); ++i) {
    for (std::size_t j = i + 1; j < manifest.ports.size(); ++j) {
      if (manifest.ports[i].name == manifest.ports[j].name) {
        throw LoadError("node type '" + manifest.id + "' declares the port '" +
                        manifest.ports[i].name + "' twice");
      }
    }
  }
  const std::string id = manifest.id;
  builders_[id] = std::move(builder);
  manifests_[id] = std::move(manifest);
}

void Factory::registerSimpleAction(const std::string& id, SimpleTick tick, PortList ports) {
  registerBuilder(NodeManifest{id, NodeKind::kAction, std::move(ports), {}, false},
                  [tick = std::move(tick)](const std::string& name,
                                           NodeConfig config) -> std::unique_ptr<TreeNode> {
                    return std::make_unique<SimpleNode<ActionNode>>(name, std::move(config), tick);
                  });
}

void Factory::registerSimpleCondition(const std::string& id, SimpleTick tick, PortList ports) {
  registerBuilder(NodeManifest{id, NodeKind::kCondition, std::move(ports), {}, false},
                  [tick = std::move(tick)](const std::string& name,
                                           NodeConfig config) -> std::unique_ptr<TreeNode> {
                    return std::make_unique<SimpleNode<ConditionNode>>(name, std::move(config),
                                                                       tick);
                  });
}

void Factory::unregisterNodeType(const std::string& id) {
  manifests_.erase(id);
  builders_.erase(id);
}

void Factory::loadPlugin(const std::string& path) {
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw LoadError("cannot load plugin " + path + ": " + (why != nullptr ? why : "unknown error"));
  }
  void* symbol = dlsym(handle, kPluginEntryPoint);
  if (symbol == nullptr) {
    dlclose(handle);
    throw LoadError("plugin " + path + " does not export " + std::string(kPluginEntryPoint) +
                    "(tactex::bt::Factory&) as extern \"C\"");
  }
  plugin_handles_.push_back(handle);
  reinterpret_cast<PluginEntryPoint>(symbol)(*this);
}

void Factory::registerScriptingEnum(const std::string& name, std::int64_t value) {
  auto [it, inserted] = enums_->emplace(name, value);
  if (!inserted && it->second != value) {
    throw LoadError("scripting enum '" + name + "' is already registered as " +
                    std::to_string(it->second) + ", cannot register it as " +
                    std::to_string(value));
  }
}

void Factory::registerTreesFromFile(const std::string& path) {
  library_->load(detail::readFile(path), path);
}

void Factory::registerTreesFromText(const std::string& xml, const std::string& origin) {
  library_->load(xml, origin);
}

void Factory::clearRegisteredTrees() {
  library_ = std::make_unique<detail::TreeLibrary>();
}

std::vector<std::string> Factory::registeredTrees() const {
  std::vector<std::string> ids;
  for (const auto& [id, def] : library_->trees)
    ids.push_back(id);
  return ids;
}

std::string Factory::mainTreeId() const {
  if (!library_->main_tree_id.empty()) {
    if (library_->trees.count(library_->main_tree_id) == 0) {
      throw LoadError(library_->first_document + ": main_tree_to_execute=\"" +
                      library_->main_tree_id + "\" names no <BehaviorTree> that was loaded");
    }
    return library_->main_tree_id;
  }
  if (library_->trees.size() == 1) return library_->trees.begin()->first;
  throw LoadError(
      (library_->first_document.empty() ? std::string("<no document>") : library_->first_document) +
      ": " + std::to_string(library_->trees.size()) +
      " trees are loaded and none is named by main_tree_to_execute");
}

Tree Factory::createTree(const std::string& tree_id, Blackboard::Ptr root) const {
  return TreeBuilder(*this).build(tree_id, std::move(root));
}

Tree Factory::createMainTree(Blackboard::Ptr root) const {
  return createTree(mainTreeId(), std::move(root));
}

Tree Factory::createTreeFromFile(const std::string& path, Blackboard::Ptr root) {
  clearRegisteredTrees();
  registerTreesFromFile(path);
  return createMainTree(std::move(root));
}

Tree Factory::createTreeFromText(const std::string& xml, Blackboard::Ptr root) {
  clearRegisteredTrees();
  registerTreesFromText(xml);
  return createMainTree(std::move(root));
}

}  // namespace tactex::bt
