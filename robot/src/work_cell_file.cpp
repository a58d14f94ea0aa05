#include "tactex/robot/work_cell_file.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "tactex/geometry/mesh_file.hpp"
#include "tactex/robot/hole_contour.hpp"

namespace tactex::robot {
namespace {

class LineReader {
 public:
  LineReader(const std::string& source, int line, const std::string& text)
      : source_(source), line_(line), stream_(text) {}

  [[noreturn]] void fail(const std::string& message) const {
    throw std::invalid_argument(source_ + ":" + std::to_string(line_) + ": " + message);
  }
  std::string word(const char* what) {
    std::string value;
    if (!(stream_ >> value)) fail(std::string("missing ") + what);
    return value;
  }
  double number(const char* what) {
    const std::string token = word(what);
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(token, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != token.size() || !std::isfinite(value)) {
      fail(std::string(what) + " '" + token + "' is not a finite number");
    }
    return value;
  }
  double positive(const char* what) {
    const double value = number(what);
    if (value <= 0.0) fail(std::string(what) + " must be > 0, got " + std::to_string(value));
    return value;
  }
  Eigen::Isometry3d pose() {
    Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
    const double x = number("pose x"), y = number("pose y"), z = number("pose z");
    const double roll = number("pose roll"), pitch = number("pose pitch"), yaw = number("pose yaw");
    result.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
    result.translation() << x, y, z;
    return result;
  }
  bool atEnd() {
    std::string rest;
    return !(stream_ >> rest) ? true : (pushed_ = rest, false);
  }
  void requireEnd() {
    if (!atEnd()) fail("unexpected '" + pushed_ + "' at the end of the record");
  }
  std::string pushed() const { return pushed_; }

 private:
  std::string source_;
  int line_;
  std::istringstream stream_;
  std::string pushed_;
};

std::string joinPath(const std::string& folder, const std::string& file) {
  if (file.empty() || file.front() == '/' || folder.empty()) return file;
  return folder.back() == '/' ? folder + file : folder + "/" + file;
}

std::string folderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

void parseRecord(LineReader& reader, const std::string& keyword, const std::string& base,
                 WorkCell& cell, std::set<std::string>& names) {
  auto claimName = [&](const std::string& name) {
    if (!names.insert(name).second) reader.fail("duplicate fixture name '" + name + "'");
  };
  if (keyword == "support") {
    if (cell.support) reader.fail("second support record");
    SupportSurface support;
    support.top_centre << reader.number("support x"), reader.number("support y"),
        reader.number("support z");
    support.size << reader.positive("support size x"), reader.positive("support size y");
    reader.requireEnd();
    cell.support = support;
  } else if (keyword == "box") {
    CellBox box;
    box.name = reader.word("box name");
    claimName(box.name);
    box.size << reader.positive("box size x"), reader.positive("box size y"),
        reader.positive("box size z");
    box.pose = reader.pose();
    reader.requireEnd();
    cell.boxes.push_back(box);
  } else if (keyword == "mesh") {
    CellMesh mesh;
    mesh.name = reader.word("mesh name");
    claimName(mesh.name);
    mesh.path = joinPath(base, reader.word("mesh file"));
    const Eigen::Isometry3d pose = reader.pose();
    double scale = 1.0;
    if (!reader.atEnd()) {
      if (reader.pushed() != "scale")
        reader.fail("expected 'scale S', got '" + reader.pushed() + "'");
      scale = reader.positive("mesh scale");
      reader.requireEnd();
    }
    try {
      mesh.mesh = geometry::readMesh(mesh.path, scale).transformed(pose);
    } catch (const std::invalid_argument& error) {
      reader.fail(std::string("mesh file ") + error.what());
    }
    cell.meshes.push_back(std::move(mesh));
  } else if (keyword == "plate") {
    if (cell.plate) reader.fail("second plate record");
    HolePlate plate;
    plate.pose = reader.pose();
    plate.thickness = reader.positive("plate thickness");
    plate.size << reader.positive("plate size x"), reader.positive("plate size y");
    if (reader.atEnd()) reader.fail("the hole plate has no hole: expected 'hole FILE'");
    if (reader.pushed() != "hole") {
      reader.fail("expected 'hole FILE' after the plate size, got '" + reader.pushed() + "'");
    }
    const std::string hole_path = joinPath(base, reader.word("hole file"));
    reader.requireEnd();
    // The hole file's own errors name its file and line; say which cell record led there.
    try {
      plate.hole = readHoleFile(hole_path);
      plate.validate();
    } catch (const std::invalid_argument& error) {
      reader.fail(std::string("hole plate: ") + error.what());
    }
    cell.plate = plate;
  } else {
    reader.fail("unknown record '" + keyword + "' (expected support, box, mesh or plate)");
  }
}

}  // namespace

WorkCell parseWorkCell(const std::string& text, const std::string& source_name,
                       const std::string& base_folder) {
  std::istringstream stream(text);
  std::string raw;
  int line_number = 0;
  bool seen_header = false;
  WorkCell cell;  // empty: only what the file declares
  std::set<std::string> names;
  while (std::getline(stream, raw)) {
    ++line_number;
    const auto hash = raw.find('#');
    const std::string content = hash == std::string::npos ? raw : raw.substr(0, hash);
    LineReader reader(source_name, line_number, content);
    if (reader.atEnd()) continue;
    const std::string keyword = reader.pushed();
    if (!seen_header) {
      if (keyword != "tactex-cell") reader.fail("expected 'tactex-cell 1' as the first record");
      const double version = reader.number("version");
      if (version != 1.0) reader.fail("unsupported cell file version " + std::to_string(version));
      reader.requireEnd();
      seen_header = true;
      continue;
    }
    parseRecord(reader, keyword, base_folder, cell, names);
  }
  if (!seen_header) {
    throw std::invalid_argument(source_name + ":1: empty cell file, expected 'tactex-cell 1'");
  }
  return cell;
}

WorkCell readWorkCellFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::invalid_argument(path + ": cannot open the cell file");
  std::stringstream buffer;
  buffer << file.rdbuf();
  return parseWorkCell(buffer.str(), path, folderOf(path));
}

}  // namespace tactex::robot
