// The <BehaviorTree> definitions and <TreeNodesModel> entries of every loaded document.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tactex/executive/ports.hpp"
#include "xml_document.hpp"

namespace tactex::bt::detail {

struct TreeDefinition {
  std::string id;
  const XmlElement* element = nullptr;  // the <BehaviorTree> element (one child: the root node)
  const XmlDocument* document = nullptr;
};

struct TreeLibrary {
  std::vector<std::unique_ptr<XmlDocument>> documents;
  std::map<std::string, TreeDefinition> trees;
  std::map<std::string, PortList> subtree_models;
  std::string main_tree_id;  // main_tree_to_execute of the first document that names one
  std::string first_document;

  // Parses a document and the files it includes. Throws LoadError naming file and line.
  void load(std::string text, const std::string& file);
  // The text of every loaded document, built once per change of the library and shared by the
  // trees built from it.
  [[nodiscard]] std::shared_ptr<const std::string> combinedXml() const;

 private:
  void loadDocument(std::string text, const std::string& file, std::vector<std::string>& stack);
  void loadModel(const XmlElement& model, const XmlDocument& doc);

  mutable std::shared_ptr<const std::string> combined_xml_;
};

std::string readFile(const std::string& path);

}  // namespace tactex::bt::detail
