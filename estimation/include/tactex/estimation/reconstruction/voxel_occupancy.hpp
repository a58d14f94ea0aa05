// The occupied cells of a cloud that no longer moves (the keyframes of closed revolutions), kept
// so that a new cloud's compactness against it costs what the new cloud costs: how many cells
// the new points add. The grid is anchored at the origin (cell i spans [i, i+1) leaves on each
// axis), so cells from separate inserts line up.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace tactex::estimation {

class VoxelOccupancy {
 public:
  // Throws std::invalid_argument when leaf is not > 0.
  explicit VoxelOccupancy(double leaf);

  // Marks the cells of `points` occupied. Throws std::invalid_argument naming the point when a
  // coordinate is not finite or lies more than 2^20 leaves from the origin (the cell index
  // range).
  void insert(const Eigen::Matrix3Xd& points);

  [[nodiscard]] double leaf() const { return leaf_; }
  [[nodiscard]] Eigen::Index occupied() const { return static_cast<Eigen::Index>(cells_.size()); }
  // How many distinct cells of `points` are not occupied yet (insert(points) would add this
  // many). Throws like insert(). `scratch` holds the points' cells between calls.
  [[nodiscard]] Eigen::Index countAdded(const Eigen::Matrix3Xd& points,
                                        std::vector<std::uint64_t>& scratch) const;

 private:
  void cellsOf(const Eigen::Matrix3Xd& points, std::vector<std::uint64_t>& cells) const;

  double leaf_;
  std::vector<std::uint64_t> cells_;  // sorted, unique
};

}  // namespace tactex::estimation
