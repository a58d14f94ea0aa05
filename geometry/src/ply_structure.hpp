// A PLY file's header and body checked against each other before VTK's reader sees them.
// VTK 9.1's PLY reader dereferences a vertex element it did not find and reads past the end
// of a short body, so a malformed file crashes the process instead of failing; this check
// walks the file the way the reader will and refuses what it could not read.
#pragma once

#include <string>

namespace tactex::geometry::detail {

// Throws std::invalid_argument naming `path` and the header line or the element row where the
// file goes wrong: no "ply" magic or format line, an unknown keyword or type, no vertex element
// with scalar x, y and z, a face element without a vertex_indices (or vertex_index) list, or a body
// shorter than the rows the header declares (a list count that is negative or not an integer
// included).
void checkPlyStructure(const std::string& path);

}  // namespace tactex::geometry::detail
