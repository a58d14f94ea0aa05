#include "tactex/evaluation/grasp_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "tactex/estimation/scoring/acquisition.hpp"

namespace tactex::evaluation {
namespace {

const std::vector<estimation::InitialSection>& grid() {
  static const std::vector<estimation::InitialSection> sections = estimation::initialSections();
  return sections;
}

const estimation::InitialSection& section(int k) {
  if (k < 0 || k >= graspGridSize()) {
    throw std::out_of_range("initial grasp " + std::to_string(k) + " out of range, expected 0.." +
                            std::to_string(graspGridSize() - 1));
  }
  return grid()[static_cast<std::size_t>(k)];
}

// Angle between two unit vectors, robust near 0 and pi.
double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

int graspGridSize() {
  return static_cast<int>(grid().size());
}

Eigen::Quaterniond initialGraspInHand(int k) {
  // initialSections' orientation puts the section axis along world z; the rollers turn the
  // object about hand y at zero pitch, and Rx(-pi/2) takes z to y.
  return (Eigen::Quaterniond(Eigen::AngleAxisd(-M_PI / 2.0, Eigen::Vector3d::UnitX())) *
          section(k).orientation)
      .normalized();
}

Eigen::Vector3d graspSectionAxis(int k) {
  const estimation::OrientationAngles& angles = section(k).angles;
  return Eigen::Vector3d(std::sin(angles.tilt_polar) * std::cos(angles.tilt_azimuth),
                         std::sin(angles.tilt_polar) * std::sin(angles.tilt_azimuth),
                         std::cos(angles.tilt_polar));
}

std::vector<int> evenGraspSubset(int count) {
  const int size = graspGridSize();
  if (count < 1 || count > size) {
    throw std::invalid_argument("grasp count " + std::to_string(count) +
                                " out of range, expected 1.." + std::to_string(size));
  }
  std::vector<Eigen::Vector3d> axes;
  for (int k = 0; k < size; ++k)
    axes.push_back(graspSectionAxis(k));
  // Per grasp not yet taken: the smallest line angle and signed angle to the taken ones.
  std::vector<double> line_gap(static_cast<std::size_t>(size),
                               std::numeric_limits<double>::infinity());
  std::vector<double> axis_gap = line_gap;
  std::vector<bool> taken(static_cast<std::size_t>(size), false);
  std::vector<int> order;
  int next = 0;
  while (static_cast<int>(order.size()) < count) {
    order.push_back(next);
    taken[static_cast<std::size_t>(next)] = true;
    for (int k = 0; k < size; ++k) {
      const auto i = static_cast<std::size_t>(k);
      const double axis = angleBetween(axes[i], axes[static_cast<std::size_t>(next)]);
      line_gap[i] = std::min(line_gap[i], std::min(axis, M_PI - axis));
      axis_gap[i] = std::min(axis_gap[i], axis);
    }
    next = -1;
    for (int k = 0; k < size; ++k) {
      const auto i = static_cast<std::size_t>(k);
      if (taken[i]) continue;
      // The grid's angles repeat exactly, so equal gaps compare equal only up to rounding.
      constexpr double kSame = 1e-9;
      if (next < 0) {
        next = k;
        continue;
      }
      const auto j = static_cast<std::size_t>(next);
      if (line_gap[i] > line_gap[j] + kSame ||
          (std::abs(line_gap[i] - line_gap[j]) <= kSame && axis_gap[i] > axis_gap[j] + kSame)) {
        next = k;
      }
    }
  }
  return order;
}

}  // namespace tactex::evaluation
