// Choosing a file reader by the file's extension.
#pragma once

#include <string>

namespace tactex::geometry {

// The extension of the file name in `path`, lower-case and without the dot: "stl" for
// "parts/Clamp.STL", "" when the file name has none (a dot in a folder name does not count).
[[nodiscard]] std::string lowerCaseExtension(const std::string& path);

}  // namespace tactex::geometry
