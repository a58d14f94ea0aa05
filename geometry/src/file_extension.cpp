#include "tactex/geometry/file_extension.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace tactex::geometry {

std::string lowerCaseExtension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  if (!extension.empty()) extension.erase(0, 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

}  // namespace tactex::geometry
