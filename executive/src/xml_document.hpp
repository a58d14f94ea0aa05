// A small owned DOM of an XML file, so that trees can be built long after the text is gone and
// every element keeps its line number for error messages.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tactex::bt::detail {

struct XmlElement {
  std::string tag;
  int line = 0;
  std::vector<std::pair<std::string, std::string>> attributes;  // in document order
  std::vector<XmlElement> children;
  std::string text;  // the element's own text, if any

  [[nodiscard]] const std::string* attribute(std::string_view name) const {
    for (const auto& [key, value] : attributes) {
      if (key == name) return &value;
    }
    return nullptr;
  }
};

struct XmlDocument {
  std::string file;                                // path as given, or "<text>"
  std::shared_ptr<const std::string> shared_file;  // the same, for the nodes built from it
  std::string text;
  XmlElement root;
};

// Parses text; throws LoadError "FILE:LINE: ..." when the XML is not well formed.
XmlDocument parseXml(std::string text, const std::string& file);

}  // namespace tactex::bt::detail
