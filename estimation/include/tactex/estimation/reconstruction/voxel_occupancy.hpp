// The occupied cells of a cloud that no longer moves (the keyframes of closed revolutions), kept
// so that a new cloud's compactness against it costs what the new cloud costs: how many cells
// the new points add. The grid is anchored at the origin (cell i spans [i, i+1) leaves on each
// axis), so cells from separate inserts line up.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace tactex::estimation {

class VoxelOccupancy {
 public:
  // Buffers countAdded() reuses between calls.
  struct Scratch {
    std::vector<std::array<int, 3>> cells;
    std::vector<std::uint64_t> words;
  };

  // Throws std::invalid_argument when leaf is not > 0.
  explicit VoxelOccupancy(double leaf);

  // Marks the cells of `points` occupied. Throws std::invalid_argument naming the point when a
  // coordinate is not finite or lies 2^20 leaves or more from the origin (the cell index range).
  void insert(const Eigen::Matrix3Xd& points);

  [[nodiscard]] double leaf() const { return leaf_; }
  [[nodiscard]] Eigen::Index occupied() const { return static_cast<Eigen::Index>(keys_.size()); }
  // How many distinct cells of `points` are not occupied yet (insert(points) would add this
  // many). Throws like insert().
  [[nodiscard]] Eigen::Index countAdded(const Eigen::Matrix3Xd& points, Scratch& scratch) const;

 private:
  [[nodiscard]] bool occupiedCell(const std::array<int, 3>& cell) const;

  double leaf_;
  std::vector<std::uint64_t> keys_;  // sorted, unique: the three indices packed, 21 bits each
  // The same cells as a bitmap over their bounding box (empty when that box is too large):
  // membership in one lookup instead of a search of keys_.
  std::array<int, 3> low_{0, 0, 0};
  std::array<std::int64_t, 3> size_{0, 0, 0};
  std::vector<std::uint64_t> bits_;
};

}  // namespace tactex::estimation
