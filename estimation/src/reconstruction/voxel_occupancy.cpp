#include "tactex/estimation/reconstruction/voxel_occupancy.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace tactex::estimation {
namespace {

constexpr int kBits = 21;  // per axis: 3 x 21 bits fit one 64-bit key
constexpr double kHalfRange = static_cast<double>(std::int64_t{1} << (kBits - 1));

}  // namespace

VoxelOccupancy::VoxelOccupancy(double leaf) : leaf_(leaf) {
  if (!(leaf > 0.0)) {
    std::ostringstream message;
    message << "VoxelOccupancy: leaf " << leaf << " m, expected > 0";
    throw std::invalid_argument(message.str());
  }
}

void VoxelOccupancy::cellsOf(const Eigen::Matrix3Xd& points,
                             std::vector<std::uint64_t>& cells) const {
  cells.resize(static_cast<std::size_t>(points.cols()));
  const double inverse = 1.0 / leaf_;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    std::uint64_t key = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const double index = std::floor(points(axis, i) * inverse);
      if (!(std::abs(index) < kHalfRange)) {
        std::ostringstream message;
        message << "VoxelOccupancy: point " << i << " (" << points.col(i).transpose()
                << ") is not finite or lies beyond 2^20 cells of " << leaf_ << " m from the origin";
        throw std::invalid_argument(message.str());
      }
      key = (key << kBits) |
            static_cast<std::uint64_t>(static_cast<std::int64_t>(index + kHalfRange));
    }
    cells[static_cast<std::size_t>(i)] = key;
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
}

void VoxelOccupancy::insert(const Eigen::Matrix3Xd& points) {
  std::vector<std::uint64_t> added;
  cellsOf(points, added);
  std::vector<std::uint64_t> merged;
  merged.reserve(cells_.size() + added.size());
  std::set_union(cells_.begin(), cells_.end(), added.begin(), added.end(),
                 std::back_inserter(merged));
  cells_.swap(merged);
}

Eigen::Index VoxelOccupancy::countAdded(const Eigen::Matrix3Xd& points,
                                        std::vector<std::uint64_t>& scratch) const {
  cellsOf(points, scratch);
  // Both sorted: one merge-like walk.
  Eigen::Index added = 0;
  auto known = cells_.begin();
  for (const std::uint64_t cell : scratch) {
    known = std::lower_bound(known, cells_.end(), cell);
    if (known == cells_.end() || *known != cell) ++added;
  }
  return added;
}

}  // namespace tactex::estimation
