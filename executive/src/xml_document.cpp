#include "xml_document.hpp"

#include <tinyxml2.h>

#include "tactex/executive/errors.hpp"

namespace tactex::bt::detail {
namespace {

XmlElement convert(const tinyxml2::XMLElement& element) {
  XmlElement out;
  out.tag = element.Name();
  out.line = element.GetLineNum();
  if (const char* text = element.GetText()) out.text = text;
  for (const tinyxml2::XMLAttribute* a = element.FirstAttribute(); a != nullptr; a = a->Next()) {
    out.attributes.emplace_back(a->Name(), a->Value());
  }
  for (const tinyxml2::XMLElement* child = element.FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    out.children.push_back(convert(*child));
  }
  return out;
}

}  // namespace

XmlDocument parseXml(std::string text, const std::string& file) {
  tinyxml2::XMLDocument doc;
  const tinyxml2::XMLError error = doc.Parse(text.c_str(), text.size());
  if (error != tinyxml2::XML_SUCCESS) {
    const char* detail = doc.ErrorStr();
    throw LoadError(file + ":" + std::to_string(doc.ErrorLineNum()) +
                    ": malformed XML: " + (detail != nullptr ? detail : "parse error") +
                    " (expected a well-formed BTCPP_format=\"4\" document)");
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (root == nullptr) throw LoadError(file + ":1: the XML has no root element, expected <root>");
  XmlDocument out;
  out.file = file;
  out.shared_file = std::make_shared<const std::string>(file);
  out.text = std::move(text);
  out.root = convert(*root);
  return out;
}

}  // namespace tactex::bt::detail
