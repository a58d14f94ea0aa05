#include "tactex/robot/work_cell.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/robot/hole_plate_mesh.hpp"

namespace tactex::robot {

double HolePlate::rimRadius(double theta) const {
  const double c = std::abs(std::cos(theta));
  const double s = std::abs(std::sin(theta));
  const double infinity = std::numeric_limits<double>::infinity();
  const double along_x = c > 1e-12 ? 0.5 * size.x() / c : infinity;
  const double along_y = s > 1e-12 ? 0.5 * size.y() / s : infinity;
  return std::min(along_x, along_y);
}

int HolePlate::holeSampleAtTheEdge() const {
  for (int i = 0; i < hole.size(); ++i) {
    const auto sample = static_cast<std::size_t>(i);
    if (!(hole.radius()[sample] < 0.999 * rimRadius(hole.theta()[sample]))) return i;
  }
  return -1;
}

void HolePlate::validate() const {
  if (!(thickness > 0.0) || !std::isfinite(thickness)) {
    std::ostringstream message;
    message << "hole plate: thickness " << thickness << " m, expected > 0";
    throw std::invalid_argument(message.str());
  }
  if (!(size.x() > 0.0) || !(size.y() > 0.0) || !size.allFinite()) {
    throw std::invalid_argument("hole plate: size must be positive in x and y");
  }
  if (const int i = holeSampleAtTheEdge(); i >= 0) {
    std::ostringstream message;
    message << "hole plate: hole sample " << i << " (radius "
            << hole.radius()[static_cast<std::size_t>(i)] << " m) reaches the plate's edge";
    throw std::invalid_argument(message.str());
  }
}

WorkCell WorkCell::standard() {
  WorkCell cell;
  cell.support = SupportSurface{};
  cell.plate = HolePlate{};
  return cell;
}

const SupportSurface& WorkCell::requireSupport(const std::string& user) const {
  if (!support) throw std::invalid_argument(user + ": the work cell has no support surface");
  return *support;
}

const HolePlate& WorkCell::requirePlate(const std::string& user) const {
  if (!plate) throw std::invalid_argument(user + ": the work cell has no hole plate");
  return *plate;
}

std::vector<std::pair<std::string, geometry::TriangleMesh>> WorkCell::obstacles() const {
  std::vector<std::pair<std::string, geometry::TriangleMesh>> result;
  if (support) {
    constexpr double kSlab = 0.02;  // m
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = support->top_centre - Eigen::Vector3d(0, 0, 0.5 * kSlab);
    result.emplace_back(
        "support", geometry::boxMesh(Eigen::Vector3d(support->size.x(), support->size.y(), kSlab))
                       .transformed(pose));
  }
  for (const CellBox& box : boxes)
    result.emplace_back(box.name, geometry::boxMesh(box.size).transformed(box.pose));
  for (const CellMesh& mesh : meshes)
    result.emplace_back(mesh.name, mesh.mesh);
  if (plate) result.emplace_back("plate", holePlateMesh(*plate).transformed(plate->pose));
  return result;
}

}  // namespace tactex::robot
