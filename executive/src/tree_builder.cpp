// Turns a tree definition from the library into live nodes: resolves node IDs, binds ports,
// compiles conditions, creates subtree blackboards. Every error names file and line.
#include "tree_builder.hpp"

#include <algorithm>
#include <array>

#include "builtin_nodes.hpp"
#include "tactex/executive/errors.hpp"

namespace tactex::bt {
namespace {

using detail::TreeDefinition;
using detail::XmlDocument;
using detail::XmlElement;

constexpr std::array<std::pair<const char*, PreCondition>, 4> kPreConditionAttributes{{
    {"_failureIf", PreCondition::kFailureIf},
    {"_successIf", PreCondition::kSuccessIf},
    {"_skipIf", PreCondition::kSkipIf},
    {"_while", PreCondition::kWhile},
}};
constexpr std::array<std::pair<const char*, PostCondition>, 4> kPostConditionAttributes{{
    {"_onHalted", PostCondition::kOnHalted},
    {"_onFailure", PostCondition::kOnFailure},
    {"_onSuccess", PostCondition::kOnSuccess},
    {"_post", PostCondition::kAlways},
}};
constexpr std::array<const char*, 5> kExplicitTags{"Action", "Condition", "Control", "Decorator",
                                                   "SubTree"};
constexpr int kMaxDepth = 256;

bool isConditionAttribute(std::string_view name) {
  for (const auto& [attr, pre] : kPreConditionAttributes) {
    if (name == attr) return true;
  }
  for (const auto& [attr, post] : kPostConditionAttributes) {
    if (name == attr) return true;
  }
  return false;
}

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "(none)" : out;
}

// SubTree literals are typed the way BehaviorTree.CPP 4.10 types them: whole numbers become
// integers, other numbers reals, the rest stays text.
Value typedLiteral(const std::string& text) {
  Value number = parseNumber(text);
  return number.empty() ? Value(text) : number;
}

}  // namespace

TreeBuilder::TreeBuilder(const Factory& factory) : factory_(factory) {}

std::string TreeBuilder::where(const XmlDocument& doc, const XmlElement& element) {
  return doc.file + ":" + std::to_string(element.line);
}

Tree TreeBuilder::build(const std::string& tree_id, Blackboard::Ptr root_blackboard) {
  const auto& library = *factory_.library_;
  auto it = library.trees.find(tree_id);
  if (it == library.trees.end()) {
    std::vector<std::string> known;
    for (const auto& [id, def] : library.trees)
      known.push_back(id);
    throw LoadError("no tree with ID '" + tree_id +
                    "' is registered; known trees: " + joinNames(known));
  }
  tree_ = Tree();
  tree_.enums_ = factory_.enums_;
  tree_.context_->setScriptLimits(factory_.script_limits_);
  tree_.source_xml_ = library.combinedXml();
  if (!root_blackboard) root_blackboard = Blackboard::create();
  tree_.subtrees_.push_back(SubtreeInstance{tree_id, tree_id, root_blackboard});
  current_subtree_ = 0;
  ancestry_ = {tree_id};
  tree_.root_ = buildTreeBody(it->second, root_blackboard, tree_id, 0);
  return std::move(tree_);
}

TreeNode* TreeBuilder::buildTreeBody(const TreeDefinition& def, const Blackboard::Ptr& blackboard,
                                     const std::string& instance_path, int depth) {
  return buildNode(*def.document, def.element->children.front(), blackboard, instance_path,
                   depth + 1);
}

std::string TreeBuilder::nodeTypeOf(const XmlDocument& doc, const XmlElement& element) {
  const bool is_explicit =
      std::find_if(kExplicitTags.begin(), kExplicitTags.end(),
                   [&](const char* tag) { return element.tag == tag; }) != kExplicitTags.end();
  if (!is_explicit) {
    if (element.attribute("ID") != nullptr && factory_.manifests_.count(element.tag) != 0) {
      throw LoadError(where(doc, element) + ": <" + element.tag +
                      "> must not have an ID attribute (write <Action ID=\"" + element.tag +
                      "\"/> or <" + element.tag + "/>)");
    }
    return element.tag;
  }
  if (element.tag == "SubTree") return "SubTree";
  const std::string* id = element.attribute("ID");
  if (id == nullptr || id->empty()) {
    throw LoadError(where(doc, element) + ": <" + element.tag + "> needs an ID attribute");
  }
  return *id;
}

std::string TreeBuilder::suggestion(const std::string& id) const {
  std::string best;
  std::size_t best_distance = SIZE_MAX;
  for (const auto& [name, manifest] : factory_.manifests_) {
    const std::size_t d = editDistance(id, name);
    if (d < best_distance) {
      best_distance = d;
      best = name;
    }
  }
  if (best.empty() || best_distance > std::max<std::size_t>(3, id.size() / 2)) return "";
  return "; did you mean '" + best + "'?";
}

TreeNode* TreeBuilder::buildNode(const XmlDocument& doc, const XmlElement& element,
                                 const Blackboard::Ptr& blackboard,
                                 const std::string& instance_path, int depth) {
  if (depth > kMaxDepth) {
    throw LoadError(where(doc, element) + ": the tree is nested deeper than " +
                    std::to_string(kMaxDepth) + " levels");
  }
  const std::string type_id = nodeTypeOf(doc, element);
  if (type_id == "SubTree") return buildSubtree(doc, element, blackboard, instance_path, depth);

  auto manifest_it = factory_.manifests_.find(type_id);
  if (manifest_it == factory_.manifests_.end()) {
    std::string hint = suggestion(type_id);
    if (factory_.library_->trees.count(type_id) != 0) {
      hint = "; '" + type_id + "' is a tree: use <SubTree ID=\"" + type_id + "\"/>";
    }
    throw LoadError(where(doc, element) + ": unknown node type '" + type_id + "' (not registered)" +
                    hint);
  }
  const NodeManifest& manifest = manifest_it->second;
  checkChildCount(doc, element, manifest);

  NodeConfig config;
  config.blackboard = blackboard;
  config.enums = factory_.enums_.get();
  config.registration_id = type_id;
  config.uid = ++next_uid_;
  config.location = {doc.shared_file, element.line};
  config.context = &tree_.context();
  const std::string* name_attr = element.attribute("name");
  const std::string name = name_attr != nullptr ? *name_attr : type_id;
  config.path =
      instance_path + "/" + name + (name_attr == nullptr ? "::" + std::to_string(config.uid) : "");
  config.ports = bindPorts(doc, element, manifest, *blackboard);
  config.conditions = compileConditions(doc, element);

  config.subtree_index = current_subtree_;
  std::unique_ptr<TreeNode> node;
  try {
    node = factory_.builders_.at(type_id)(name, std::move(config));
  } catch (const LoadError&) {
    throw;
  } catch (const std::exception& e) {
    throw LoadError(where(doc, element) + ": <" + element.tag + ">: " + e.what());
  }
  TreeNode* raw = node.get();
  tree_.nodes_.push_back(std::move(node));
  attachChildren(doc, element, *raw, blackboard, instance_path, depth);
  return raw;
}

void TreeBuilder::checkChildCount(const XmlDocument& doc, const XmlElement& element,
                                  const NodeManifest& manifest) {
  const std::size_t n = element.children.size();
  const std::string what = where(doc, element) + ": <" + element.tag + "> (" + manifest.id + ")";
  switch (manifest.kind) {
    case NodeKind::kControl:
      if (n == 0) throw LoadError(what + " needs at least one child");
      break;
    case NodeKind::kDecorator:
    case NodeKind::kSubTree:
      if (n != 1) {
        throw LoadError(what + " has " + std::to_string(n) + " children, expected exactly one");
      }
      break;
    case NodeKind::kAction:
    case NodeKind::kCondition:
      if (n != 0) throw LoadError(what + " is a leaf and must not have children");
      break;
  }
}

void TreeBuilder::attachChildren(const XmlDocument& doc, const XmlElement& element, TreeNode& node,
                                 const Blackboard::Ptr& blackboard,
                                 const std::string& instance_path, int depth) {
  if (auto* control = dynamic_cast<ControlNode*>(&node)) {
    for (const XmlElement& child : element.children) {
      control->addChild(buildNode(doc, child, blackboard, instance_path, depth + 1));
    }
    const std::size_t n = control->childrenCount();
    if (n < control->minChildren() || n > control->maxChildren()) {
      const std::string range =
          control->minChildren() == control->maxChildren()
              ? std::to_string(control->minChildren())
              : std::to_string(control->minChildren()) + " to " +
                    (control->maxChildren() == SIZE_MAX ? std::string("any")
                                                        : std::to_string(control->maxChildren()));
      throw LoadError(where(doc, element) + ": <" + element.tag + "> has " + std::to_string(n) +
                      " children, expected " + range);
    }
  } else if (auto* decorator = dynamic_cast<DecoratorNode*>(&node)) {
    decorator->setChild(
        buildNode(doc, element.children.front(), blackboard, instance_path, depth + 1));
  }
}

std::vector<PortBinding> TreeBuilder::bindPorts(const XmlDocument& doc, const XmlElement& element,
                                                const NodeManifest& manifest,
                                                Blackboard& blackboard) {
  // Every attribute must be a declared port, a condition, or one of the reserved names.
  for (const auto& attribute : element.attributes) {
    const std::string& attr = attribute.first;
    if (attr == "name" || attr == "ID" || isConditionAttribute(attr)) continue;
    if (!attr.empty() && attr.front() == '_') continue;  // tool metadata such as _description
    const bool declared = std::any_of(manifest.ports.begin(), manifest.ports.end(),
                                      [&](const PortInfo& p) { return p.name == attr; });
    if (!declared) {
      std::vector<std::string> names;
      for (const PortInfo& p : manifest.ports)
        names.push_back(p.name);
      throw LoadError(where(doc, element) + ": <" + element.tag + "> has no port named '" + attr +
                      "'; the ports of " + manifest.id + " are: " + joinNames(names));
    }
  }
  std::vector<PortBinding> bindings;
  bindings.reserve(manifest.ports.size());
  for (const PortInfo& port : manifest.ports) {
    PortBinding binding;
    binding.info = &port;
    const std::string* given = element.attribute(port.name);
    const std::string* text =
        given != nullptr ? given : (port.default_text ? &*port.default_text : nullptr);
    if (text == nullptr) {
      if (port.required) {
        throw LoadError(where(doc, element) + ": <" + element.tag + "> needs the port '" +
                        port.name + "' (" + port.type.name + "), which has no default");
      }
      bindings.push_back(std::move(binding));
      continue;
    }
    std::string_view key;
    if (*text == "{=}" || *text == "=") {
      key = port.name;
    }
    if (!key.empty() || isBlackboardReference(*text, &key)) {
      binding.is_reference = true;
      binding.key = std::string(key);
      if (given != nullptr) {
        try {
          binding.entry = &blackboard.ensure(binding.key, port.type);
        } catch (const LoadError& e) {
          throw LoadError(where(doc, element) + ": <" + element.tag + "> port '" + port.name +
                          "': " + e.what());
        }
      }
    } else {
      binding.literal = parsePortLiteral(doc, element, port, *text);
    }
    bindings.push_back(std::move(binding));
  }
  return bindings;
}

Value TreeBuilder::parsePortLiteral(const XmlDocument& doc, const XmlElement& element,
                                    const PortInfo& port, const std::string& text) {
  try {
    return port.type.parseLiteral(text);
  } catch (const std::exception& e) {
    auto enum_value = factory_.enums_->find(text);
    if (enum_value != factory_.enums_->end()) return Value(enum_value->second);
    throw LoadError(where(doc, element) + ": <" + element.tag + "> port '" + port.name + "' = \"" +
                    text + "\" is not a valid " + port.type.name + ": " + e.what());
  }
}

std::unique_ptr<NodeConditions> TreeBuilder::compileConditions(const XmlDocument& doc,
                                                               const XmlElement& element) {
  std::unique_ptr<NodeConditions> conditions;
  auto compile = [&](const char* attr, auto slot) {
    const std::string* code = element.attribute(attr);
    if (code == nullptr) return;
    if (!conditions) conditions = std::make_unique<NodeConditions>();
    try {
      slot() = Script::compile(*code);
    } catch (const ScriptSyntaxError& e) {
      throw LoadError(where(doc, element) + ": <" + element.tag + "> " + attr + "=\"" + *code +
                      "\": " + e.what());
    }
  };
  for (const auto& pre : kPreConditionAttributes) {
    const auto slot = static_cast<std::size_t>(pre.second);
    compile(pre.first, [&]() -> Script& { return conditions->pre[slot]; });
  }
  for (const auto& post : kPostConditionAttributes) {
    const auto slot = static_cast<std::size_t>(post.second);
    compile(post.first, [&]() -> Script& { return conditions->post[slot]; });
  }
  return conditions;
}

TreeNode* TreeBuilder::buildSubtree(const XmlDocument& doc, const XmlElement& element,
                                    const Blackboard::Ptr& parent_blackboard,
                                    const std::string& instance_path, int depth) {
  const std::string* id = element.attribute("ID");
  if (id == nullptr || id->empty()) {
    throw LoadError(where(doc, element) + ": <SubTree> needs an ID naming the tree to run");
  }
  const auto& library = *factory_.library_;
  auto def_it = library.trees.find(*id);
  if (def_it == library.trees.end()) {
    std::vector<std::string> known;
    for (const auto& [tree_id, def] : library.trees)
      known.push_back(tree_id);
    throw LoadError(where(doc, element) + ": <SubTree ID=\"" + *id +
                    "\"> refers to an unknown tree; known trees: " + joinNames(known));
  }
  if (!element.children.empty()) {
    throw LoadError(where(doc, element) + ": <SubTree ID=\"" + *id +
                    "\"> must not have children (its body is the tree's definition)");
  }
  if (std::find(ancestry_.begin(), ancestry_.end(), *id) != ancestry_.end()) {
    std::string chain;
    for (const auto& a : ancestry_)
      chain += a + " -> ";
    throw LoadError(where(doc, element) + ": tree '" + *id + "' contains itself: " + chain + *id);
  }

  NodeConfig config;
  config.blackboard = parent_blackboard;
  config.enums = factory_.enums_.get();
  config.registration_id = "SubTree";
  config.uid = ++next_uid_;
  config.location = {doc.shared_file, element.line};
  config.context = &tree_.context();
  const std::string* name_attr = element.attribute("name");
  const std::string name = name_attr != nullptr ? *name_attr : *id;
  const std::string path =
      instance_path + "/" + name + (name_attr == nullptr ? "::" + std::to_string(config.uid) : "");
  config.path = path;
  config.conditions = compileConditions(doc, element);
  config.subtree_index = current_subtree_;

  auto blackboard = Blackboard::create(parent_blackboard);
  bool auto_remap = false;
  if (const std::string* remap = element.attribute("_autoremap")) {
    if (!parseBool(*remap, auto_remap)) {
      throw LoadError(where(doc, element) + ": _autoremap=\"" + *remap +
                      "\" is not a bool (true/false)");
    }
  }
  std::vector<std::string> remapped;
  for (const auto& [attr, value] : element.attributes) {
    if (attr == "ID" || attr == "name" || attr.empty() || attr.front() == '_') continue;
    remapSubtreePort(*blackboard, attr, value);
    remapped.push_back(attr);
  }
  applySubtreeModel(doc, element, *id, *blackboard, remapped, auto_remap);
  // Only now: literals above must land in the subtree's own blackboard, never the parent's.
  blackboard->setAutoRemap(auto_remap);

  auto node = makeSubTreeNode(name, std::move(config), *id);
  TreeNode* raw = node.get();
  tree_.nodes_.push_back(std::move(node));
  tree_.subtrees_.push_back(SubtreeInstance{*id, path, blackboard});
  ancestry_.push_back(*id);
  const std::size_t parent_subtree = current_subtree_;
  current_subtree_ = tree_.subtrees_.size() - 1;
  static_cast<DecoratorNode*>(raw)->setChild(
      buildTreeBody(def_it->second, blackboard, path, depth));
  current_subtree_ = parent_subtree;
  ancestry_.pop_back();
  return raw;
}

void TreeBuilder::remapSubtreePort(Blackboard& blackboard, const std::string& port,
                                   const std::string& value) {
  std::string_view key;
  if (value == "{=}") {
    blackboard.addRemapping(port, port);
  } else if (isBlackboardReference(value, &key)) {
    blackboard.addRemapping(port, key);
  } else {
    blackboard.set(port, typedLiteral(value));
  }
}

void TreeBuilder::applySubtreeModel(const XmlDocument& doc, const XmlElement& element,
                                    const std::string& id, Blackboard& blackboard,
                                    const std::vector<std::string>& remapped, bool auto_remap) {
  auto model_it = factory_.library_->subtree_models.find(id);
  if (model_it == factory_.library_->subtree_models.end() || auto_remap) return;
  for (const PortInfo& port : model_it->second) {
    if (std::find(remapped.begin(), remapped.end(), port.name) != remapped.end()) continue;
    if (!port.default_text) {
      throw LoadError(where(doc, element) + ": <SubTree ID=\"" + id + "\"> must set the port '" +
                      port.name + "', which its <TreeNodesModel> declares without a default");
    }
    remapSubtreePort(blackboard, port.name, *port.default_text);
  }
}

}  // namespace tactex::bt
