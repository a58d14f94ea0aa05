#include "ply_structure.hpp"

#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace tactex::geometry::detail {
namespace {

enum class Format { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

struct ScalarType {
  int bytes = 0;
  bool is_signed = false;
  bool is_integer = false;
};

// The type names the PLY format defines, both spellings.
const std::map<std::string, ScalarType>& scalarTypes() {
  static const std::map<std::string, ScalarType> types{
      {"char", {1, true, true}},    {"int8", {1, true, true}},     {"uchar", {1, false, true}},
      {"uint8", {1, false, true}},  {"short", {2, true, true}},    {"int16", {2, true, true}},
      {"ushort", {2, false, true}}, {"uint16", {2, false, true}},  {"int", {4, true, true}},
      {"int32", {4, true, true}},   {"uint", {4, false, true}},    {"uint32", {4, false, true}},
      {"float", {4, true, false}},  {"float32", {4, true, false}}, {"double", {8, true, false}},
      {"float64", {8, true, false}}};
  return types;
}

struct Property {
  std::string name;
  bool is_list = false;
  ScalarType count;  // lists only
  ScalarType item;
};

struct Element {
  std::string name;
  long long rows = 0;
  int header_line = 0;
  std::vector<Property> properties;
};

class PlyError {
 public:
  explicit PlyError(std::string path) : path_(std::move(path)) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument(path_ + ": " + what);
  }
  [[noreturn]] void atLine(int line, const std::string& what) const {
    fail("header line " + std::to_string(line) + ": " + what);
  }
  [[noreturn]] void shortBody(const Element& element, long long row,
                              const std::string& what) const {
    fail("element '" + element.name + "' (header line " + std::to_string(element.header_line) +
         ", " + std::to_string(element.rows) + " rows): row " + std::to_string(row + 1) + " " +
         what);
  }

 private:
  std::string path_;
};

ScalarType typeAt(const std::string& name, int line, const PlyError& error) {
  const auto it = scalarTypes().find(name);
  if (it == scalarTypes().end()) error.atLine(line, "unknown property type '" + name + "'");
  return it->second;
}

bool parseCount(const std::string& text, long long& value) {
  try {
    std::size_t used = 0;
    value = std::stoll(text, &used);
    return used == text.size() && value >= 0;
  } catch (const std::exception&) {
    return false;
  }
}

void checkAsciiBody(std::istream& body, const std::vector<Element>& elements,
                    const PlyError& error) {
  std::string token;
  for (const Element& element : elements) {
    for (long long row = 0; row < element.rows; ++row) {
      for (const Property& property : element.properties) {
        if (!(body >> token)) error.shortBody(element, row, "ends before '" + property.name + "'");
        if (!property.is_list) continue;
        long long items = 0;
        if (!parseCount(token, items)) {
          error.shortBody(element, row,
                          "gives '" + token + "' as the length of list '" + property.name +
                              "', expected a count >= 0");
        }
        for (long long i = 0; i < items; ++i) {
          if (!(body >> token)) {
            error.shortBody(element, row,
                            "ends inside list '" + property.name + "' (" + std::to_string(i) +
                                " of " + std::to_string(items) + " entries)");
          }
        }
      }
    }
  }
}

// The integer of `type` stored at `bytes`, in the file's byte order.
long long readInteger(const unsigned char* bytes, const ScalarType& type, bool big_endian) {
  std::uint64_t raw = 0;
  for (int i = 0; i < type.bytes; ++i) {
    const int shift = 8 * (big_endian ? type.bytes - 1 - i : i);
    raw |= static_cast<std::uint64_t>(bytes[i]) << shift;
  }
  if (type.is_signed && type.bytes < 8 && (raw >> (8 * type.bytes - 1)) != 0) {
    raw |= ~std::uint64_t{0} << (8 * type.bytes);  // sign-extend
  }
  return static_cast<long long>(raw);
}

void checkBinaryBody(const std::string& content, std::size_t offset,
                     const std::vector<Element>& elements, bool big_endian, const PlyError& error) {
  const auto remaining = [&] { return content.size() - offset; };
  const auto* data = reinterpret_cast<const unsigned char*>(content.data());
  for (const Element& element : elements) {
    for (long long row = 0; row < element.rows; ++row) {
      for (const Property& property : element.properties) {
        if (!property.is_list) {
          if (remaining() < static_cast<std::size_t>(property.item.bytes)) {
            error.shortBody(element, row, "ends before '" + property.name + "'");
          }
          offset += static_cast<std::size_t>(property.item.bytes);
          continue;
        }
        if (remaining() < static_cast<std::size_t>(property.count.bytes)) {
          error.shortBody(element, row, "ends before list '" + property.name + "'");
        }
        const long long items = readInteger(data + offset, property.count, big_endian);
        offset += static_cast<std::size_t>(property.count.bytes);
        if (items < 0) {
          error.shortBody(
              element, row,
              "gives " + std::to_string(items) + " as the length of list '" + property.name + "'");
        }
        const auto need = static_cast<unsigned long long>(items) *
                          static_cast<unsigned long long>(property.item.bytes);
        if (remaining() < need) {
          error.shortBody(
              element, row,
              "ends inside list '" + property.name + "' (" + std::to_string(items) + " entries)");
        }
        offset += static_cast<std::size_t>(need);
      }
    }
  }
}

}  // namespace

void checkPlyStructure(const std::string& path) {
  const PlyError error(path);
  std::ifstream file(path, std::ios::binary);
  if (!file) error.fail("cannot open the file for reading");
  std::ostringstream whole;
  whole << file.rdbuf();
  const std::string content = whole.str();
  std::istringstream text(content);

  std::string line;
  int number = 0;
  bool has_format = false;
  bool ended = false;
  Format format = Format::kAscii;
  std::vector<Element> elements;
  while (!ended && std::getline(text, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (number == 1) {
      if (keyword != "ply") error.atLine(1, "expected the magic word 'ply'");
      continue;
    }
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") {
      ended = true;
    } else if (keyword == "format") {
      std::string name, version;
      words >> name >> version;
      if (name == "ascii") {
        format = Format::kAscii;
      } else if (name == "binary_little_endian") {
        format = Format::kBinaryLittleEndian;
      } else if (name == "binary_big_endian") {
        format = Format::kBinaryBigEndian;
      } else {
        error.atLine(number, "unknown format '" + name +
                                 "', expected ascii, binary_little_endian or binary_big_endian");
      }
      has_format = true;
    } else if (keyword == "element") {
      Element element;
      std::string rows;
      words >> element.name >> rows;
      if (element.name.empty() || !parseCount(rows, element.rows)) {
        error.atLine(number, "expected 'element NAME COUNT' with a count >= 0, got '" + line + "'");
      }
      element.header_line = number;
      elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (elements.empty()) error.atLine(number, "a property before any element");
      Property property;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type >> property.name;
        property.is_list = true;
        property.count = typeAt(count_type, number, error);
        property.item = typeAt(item_type, number, error);
        if (!property.count.is_integer) {
          error.atLine(number, "list length type '" + count_type + "' is not an integer type");
        }
      } else {
        words >> property.name;
        property.item = typeAt(type, number, error);
      }
      if (property.name.empty()) error.atLine(number, "a property without a name");
      elements.back().properties.push_back(std::move(property));
    } else {
      error.atLine(number, "unexpected '" + keyword + "' in the header");
    }
  }
  if (number == 0) error.fail("the file is empty");
  if (!ended) error.fail("the header has no end_header line");
  if (!has_format) error.fail("the header has no format line");

  const auto find = [&elements](const std::string& name) -> const Element* {
    for (const Element& element : elements) {
      if (element.name == name) return &element;
    }
    return nullptr;
  };
  const Element* vertex = find("vertex");
  if (vertex == nullptr) error.fail("the header declares no 'vertex' element");
  for (const char* axis : {"x", "y", "z"}) {
    bool found = false;
    for (const Property& property : vertex->properties)
      found = found || (property.name == axis && !property.is_list);
    if (!found) {
      error.fail("element 'vertex' (header line " + std::to_string(vertex->header_line) +
                 ") has no scalar property '" + axis + "'");
    }
  }
  if (const Element* face = find("face")) {
    bool found = false;
    for (const Property& property : face->properties)
      found = found || (property.is_list &&
                        (property.name == "vertex_indices" || property.name == "vertex_index"));
    if (!found) {
      error.fail("element 'face' (header line " + std::to_string(face->header_line) +
                 ") has no list property 'vertex_indices' (or 'vertex_index')");
    }
  }

  if (format == Format::kAscii) {
    checkAsciiBody(text, elements, error);
  } else {
    // tellg is -1 when the header ended the file without a newline: the body is then empty.
    const std::streampos position = text.tellg();
    const std::size_t offset = position < 0 ? content.size() : static_cast<std::size_t>(position);
    checkBinaryBody(content, offset, elements, format == Format::kBinaryBigEndian, error);
  }
}

}  // namespace tactex::geometry::detail
