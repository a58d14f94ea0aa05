// The <TreeNodesModel> document that tells Groot2 which node types exist and what ports they
// have, so that it can edit trees that use them.
#include <tinyxml2.h>

#include <string>

#include "tactex/executive/factory.hpp"

namespace tactex::bt {
namespace {

const char* portTag(PortDirection direction) {
  switch (direction) {
    case PortDirection::kInput:
      return "input_port";
    case PortDirection::kOutput:
      return "output_port";
    case PortDirection::kInOut:
      return "inout_port";
  }
  return "input_port";
}

// The printer escapes markup characters, but XML 1.0 has no way at all to write most control
// characters: they become spaces so that the document still parses.
std::string xmlSafe(const std::string& text) {
  std::string safe = text;
  for (char& c : safe) {
    const auto code = static_cast<unsigned char>(c);
    if (code < 0x20 && c != '\t' && c != '\n' && c != '\r') c = ' ';
  }
  return safe;
}

void printPort(tinyxml2::XMLPrinter& printer, const PortInfo& port) {
  printer.OpenElement(portTag(port.direction));
  printer.PushAttribute("name", xmlSafe(port.name).c_str());
  // "any" is our own marker, not a C++ type Groot2 could show; an untyped port has no type.
  if (!port.type.isAny()) printer.PushAttribute("type", xmlSafe(port.type.name).c_str());
  if (port.default_text) printer.PushAttribute("default", xmlSafe(*port.default_text).c_str());
  if (!port.description.empty()) printer.PushText(xmlSafe(port.description).c_str());
  printer.CloseElement();
}

void printNode(tinyxml2::XMLPrinter& printer, const NodeManifest& manifest) {
  // The tags are the NodeKind names: Action, Condition, Control, Decorator, SubTree.
  const std::string tag(toString(manifest.kind));
  printer.OpenElement(tag.c_str());
  printer.PushAttribute("ID", xmlSafe(manifest.id).c_str());
  for (const PortInfo& port : manifest.ports)
    printPort(printer, port);
  printer.CloseElement();
}

}  // namespace

std::string Factory::treeNodesModelXml(bool include_builtins) const {
  tinyxml2::XMLPrinter printer;
  printer.OpenElement("root");
  printer.PushAttribute("BTCPP_format", "4");
  printer.OpenElement("TreeNodesModel");
  for (const auto& [id, manifest] : manifests_) {
    if (manifest.builtin && !include_builtins) continue;
    printNode(printer, manifest);
  }
  printer.CloseElement();
  printer.CloseElement();
  return printer.CStr();
}

}  // namespace tactex::bt
