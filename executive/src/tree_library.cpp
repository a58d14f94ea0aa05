#include "tree_library.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tactex/executive/errors.hpp"

namespace tactex::bt::detail {
namespace {

namespace fs = std::filesystem;

std::string where(const XmlDocument& doc, const XmlElement& element) {
  return doc.file + ":" + std::to_string(element.line);
}

std::string directoryOf(const std::string& file) {
  if (file.empty() || file.front() == '<') return fs::current_path().string();
  return fs::absolute(fs::path(file)).parent_path().string();
}

PortDirection portDirection(const std::string& tag, bool& known) {
  known = true;
  if (tag == "input_port") return PortDirection::kInput;
  if (tag == "output_port") return PortDirection::kOutput;
  if (tag == "inout_port") return PortDirection::kInOut;
  known = false;
  return PortDirection::kInput;
}

}  // namespace

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LoadError(path + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void TreeLibrary::load(std::string text, const std::string& file) {
  combined_xml_.reset();
  // All or nothing: a document that fails leaves the library as it was.
  auto trees_before = trees;
  auto models_before = subtree_models;
  const std::string main_before = main_tree_id;
  const std::string first_before = first_document;
  const std::size_t documents_before = documents.size();
  try {
    std::vector<std::string> stack;
    loadDocument(std::move(text), file, stack);
  } catch (...) {
    trees = std::move(trees_before);
    subtree_models = std::move(models_before);
    main_tree_id = main_before;
    first_document = first_before;
    documents.resize(documents_before);
    throw;
  }
}

void TreeLibrary::loadDocument(std::string text, const std::string& file,
                               std::vector<std::string>& stack) {
  auto doc = std::make_unique<XmlDocument>(parseXml(std::move(text), file));
  const XmlElement& root = doc->root;
  if (root.tag != "root") {
    throw LoadError(where(*doc, root) + ": the top element is <" + root.tag +
                    ">, expected <root BTCPP_format=\"4\">");
  }
  if (const std::string* format = root.attribute("BTCPP_format"); format && *format != "4") {
    throw LoadError(where(*doc, root) + ": BTCPP_format=\"" + *format +
                    "\" is not supported, expected BTCPP_format=\"4\"");
  }
  // Only the first document loaded (not its includes, not later ones) names the main tree.
  if (first_document.empty()) {
    first_document = file;
    if (const std::string* main = root.attribute("main_tree_to_execute")) main_tree_id = *main;
  }
  const std::string canonical =
      file.front() == '<' ? file : fs::weakly_canonical(fs::absolute(file)).string();
  stack.push_back(canonical);

  std::size_t tree_elements = 0;
  for (const XmlElement& child : root.children)
    tree_elements += child.tag == "BehaviorTree";
  int unnamed = 0;
  for (const XmlElement& child : root.children) {
    if (child.tag == "include") {
      const std::string* path = child.attribute("path");
      if (path == nullptr || path->empty()) {
        throw LoadError(where(*doc, child) + ": <include> needs a path=\"...\" attribute");
      }
      fs::path resolved;
      std::string resolved_text;
      try {
        resolved =
            fs::path(*path).is_absolute() ? fs::path(*path) : fs::path(directoryOf(file)) / *path;
        resolved_text = fs::weakly_canonical(resolved).string();
      } catch (const fs::filesystem_error& error) {
        // A path the system refuses (a name longer than it allows, say) is the tree's mistake.
        throw LoadError(where(*doc, child) + ": <include path=\"" + *path +
                        "\">: " + error.code().message());
      }
      if (std::find(stack.begin(), stack.end(), resolved_text) != stack.end()) {
        throw LoadError(where(*doc, child) + ": <include path=\"" + *path +
                        "\"> includes a file that is already being loaded (an include cycle)");
      }
      std::string included;
      try {
        included = readFile(resolved.string());
      } catch (const LoadError&) {
        throw LoadError(where(*doc, child) + ": <include path=\"" + *path + "\">: cannot open " +
                        resolved.string());
      }
      loadDocument(std::move(included), resolved.string(), stack);
    } else if (child.tag == "BehaviorTree") {
      const std::string* id_attr = child.attribute("ID");
      std::string id;
      if (id_attr != nullptr && !id_attr->empty()) {
        id = *id_attr;
      } else if (tree_elements == 1) {
        id = "BehaviorTree_" + std::to_string(trees.size() + unnamed++);
      } else {
        throw LoadError(where(*doc, child) +
                        ": <BehaviorTree> needs an ID when a file holds several trees");
      }
      if (child.children.size() != 1) {
        throw LoadError(where(*doc, child) + ": <BehaviorTree ID=\"" + id + "\"> has " +
                        std::to_string(child.children.size()) +
                        " child elements, expected exactly one (the root node)");
      }
      auto existing = trees.find(id);
      if (existing != trees.end()) {
        throw LoadError(where(*doc, child) + ": a tree with ID \"" + id +
                        "\" is already defined at " +
                        where(*existing->second.document, *existing->second.element) +
                        "; tree IDs must be unique");
      }
      trees[id] = TreeDefinition{id, &child, doc.get()};
    } else if (child.tag == "TreeNodesModel") {
      loadModel(child, *doc);
    } else {
      throw LoadError(where(*doc, child) + ": unexpected <" + child.tag +
                      "> under <root>, expected <BehaviorTree>, <include> or <TreeNodesModel>");
    }
  }
  stack.pop_back();
  documents.push_back(std::move(doc));
}

void TreeLibrary::loadModel(const XmlElement& model, const XmlDocument& doc) {
  for (const XmlElement& node : model.children) {
    if (node.tag != "SubTree") continue;  // models of C++ nodes come from their registration
    const std::string* id = node.attribute("ID");
    if (id == nullptr) throw LoadError(where(doc, node) + ": <SubTree> model needs an ID");
    PortList ports;
    for (const XmlElement& port : node.children) {
      bool known = false;
      const PortDirection direction = portDirection(port.tag, known);
      if (!known) {
        throw LoadError(where(doc, port) + ": unexpected <" + port.tag +
                        "> in a model, expected input_port, output_port or inout_port");
      }
      const std::string* name = port.attribute("name");
      if (name == nullptr || name->empty()) {
        throw LoadError(where(doc, port) + ": <" + port.tag + "> needs a name");
      }
      PortInfo info;
      info.name = *name;
      info.direction = direction;
      if (const std::string* def = port.attribute("default"); def && !def->empty()) {
        info.default_text = *def;
      }
      if (const std::string* desc = port.attribute("description")) {
        info.description = *desc;
      } else {
        info.description = port.text;  // Groot2 writes descriptions as the element's text
      }
      ports.push_back(std::move(info));
    }
    subtree_models[*id] = std::move(ports);
  }
}

std::shared_ptr<const std::string> TreeLibrary::combinedXml() const {
  if (!combined_xml_) {
    std::string out;
    for (const auto& doc : documents) {
      if (!out.empty()) out += "\n";
      out += doc->text;
    }
    combined_xml_ = std::make_shared<const std::string>(std::move(out));
  }
  return combined_xml_;
}

}  // namespace tactex::bt::detail
