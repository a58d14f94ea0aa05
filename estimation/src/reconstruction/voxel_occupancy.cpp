// Cells as three integer indices. The occupied cells are kept sorted (packed keys) and, while
// their bounding box is small enough, as a bitmap over it; a new cloud is counted in a bitmap
// over its own bounding box (the sort of its keys is the fallback for a sprawling cloud), the
// same idea as occupiedVoxelCount's.
#include "tactex/estimation/reconstruction/voxel_occupancy.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace tactex::estimation {
namespace {

constexpr int kBits = 21;  // per axis: 3 x 21 bits fit one 64-bit key
constexpr int kHalfRange = 1 << (kBits - 1);
constexpr std::int64_t kMaxBitmapCells = std::int64_t{1} << 26;  // 8 MB of bits

std::array<int, 3> cellOf(const Eigen::Matrix3Xd& points, Eigen::Index i, double inverse,
                          double leaf) {
  std::array<int, 3> cell{};
  for (int axis = 0; axis < 3; ++axis) {
    const double index = std::floor(points(axis, i) * inverse);
    if (!(std::abs(index) < kHalfRange)) {
      std::ostringstream message;
      message << "VoxelOccupancy: point " << i << " (" << points.col(i).transpose()
              << ") is not finite or lies 2^20 cells of " << leaf << " m or more from the origin";
      throw std::invalid_argument(message.str());
    }
    cell[axis] = static_cast<int>(index);
  }
  return cell;
}

std::uint64_t keyOf(const std::array<int, 3>& cell) {
  std::uint64_t key = 0;
  for (int axis = 0; axis < 3; ++axis)
    key = (key << kBits) | static_cast<std::uint64_t>(cell[axis] + kHalfRange);
  return key;
}

std::array<int, 3> cellOfKey(std::uint64_t key) {
  std::array<int, 3> cell{};
  for (int axis = 2; axis >= 0; --axis) {
    cell[axis] = static_cast<int>(key & ((std::uint64_t{1} << kBits) - 1)) - kHalfRange;
    key >>= kBits;
  }
  return cell;
}

// The cells' bounding box: lowest corner and extent per axis, and the cell count (0: no cells).
std::int64_t boundingBox(const std::vector<std::array<int, 3>>& cells, std::array<int, 3>& low,
                         std::array<std::int64_t, 3>& size) {
  if (cells.empty()) return 0;
  std::array<int, 3> high = cells.front();
  low = cells.front();
  for (const std::array<int, 3>& cell : cells) {
    for (int axis = 0; axis < 3; ++axis) {
      low[axis] = std::min(low[axis], cell[axis]);
      high[axis] = std::max(high[axis], cell[axis]);
    }
  }
  for (int axis = 0; axis < 3; ++axis)
    size[axis] = static_cast<std::int64_t>(high[axis]) - low[axis] + 1;
  return size[0] * size[1] * size[2];
}

std::int64_t bitIndex(const std::array<int, 3>& cell, const std::array<int, 3>& low,
                      const std::array<std::int64_t, 3>& size) {
  return ((cell[0] - low[0]) * size[1] + (cell[1] - low[1])) * size[2] + (cell[2] - low[2]);
}

// Sets the bit; returns whether it was clear.
bool mark(std::vector<std::uint64_t>& words, std::int64_t bit) {
  std::uint64_t& word = words[static_cast<std::size_t>(bit >> 6)];
  const std::uint64_t mask = std::uint64_t{1} << (bit & 63);
  const bool clear = (word & mask) == 0;
  word |= mask;
  return clear;
}

}  // namespace

VoxelOccupancy::VoxelOccupancy(double leaf) : leaf_(leaf) {
  if (!(leaf > 0.0)) {
    std::ostringstream message;
    message << "VoxelOccupancy: leaf " << leaf << " m, expected > 0";
    throw std::invalid_argument(message.str());
  }
}

void VoxelOccupancy::insert(const Eigen::Matrix3Xd& points) {
  const double inverse = 1.0 / leaf_;
  std::vector<std::uint64_t> added(static_cast<std::size_t>(points.cols()));
  for (Eigen::Index i = 0; i < points.cols(); ++i)
    added[static_cast<std::size_t>(i)] = keyOf(cellOf(points, i, inverse, leaf_));
  std::sort(added.begin(), added.end());
  added.erase(std::unique(added.begin(), added.end()), added.end());
  std::vector<std::uint64_t> merged;
  merged.reserve(keys_.size() + added.size());
  std::set_union(keys_.begin(), keys_.end(), added.begin(), added.end(),
                 std::back_inserter(merged));
  keys_.swap(merged);

  std::vector<std::array<int, 3>> cells(keys_.size());
  std::transform(keys_.begin(), keys_.end(), cells.begin(), cellOfKey);
  const std::int64_t box = boundingBox(cells, low_, size_);
  bits_.clear();
  if (box == 0 || box > kMaxBitmapCells) return;
  bits_.assign(static_cast<std::size_t>((box + 63) / 64), 0);
  for (const std::array<int, 3>& cell : cells)
    mark(bits_, bitIndex(cell, low_, size_));
}

bool VoxelOccupancy::occupiedCell(const std::array<int, 3>& cell) const {
  if (keys_.empty()) return false;
  if (bits_.empty()) return std::binary_search(keys_.begin(), keys_.end(), keyOf(cell));
  for (int axis = 0; axis < 3; ++axis) {
    if (cell[axis] < low_[axis] || cell[axis] - low_[axis] >= size_[axis]) return false;
  }
  const std::int64_t bit = bitIndex(cell, low_, size_);
  return (bits_[static_cast<std::size_t>(bit >> 6)] >> (bit & 63)) & 1U;
}

Eigen::Index VoxelOccupancy::countAdded(const Eigen::Matrix3Xd& points, Scratch& scratch) const {
  const double inverse = 1.0 / leaf_;
  scratch.cells.resize(static_cast<std::size_t>(points.cols()));
  for (Eigen::Index i = 0; i < points.cols(); ++i)
    scratch.cells[static_cast<std::size_t>(i)] = cellOf(points, i, inverse, leaf_);
  std::array<int, 3> low{};
  std::array<std::int64_t, 3> size{};
  const std::int64_t box = boundingBox(scratch.cells, low, size);
  Eigen::Index added = 0;
  if (box <= kMaxBitmapCells) {
    scratch.words.assign(static_cast<std::size_t>((box + 63) / 64), 0);
    for (const std::array<int, 3>& cell : scratch.cells) {
      if (mark(scratch.words, bitIndex(cell, low, size)) && !occupiedCell(cell)) ++added;
    }
    return added;
  }
  // A sprawling cloud: its distinct cells by sorting their keys.
  scratch.words.resize(scratch.cells.size());
  std::transform(scratch.cells.begin(), scratch.cells.end(), scratch.words.begin(), keyOf);
  std::sort(scratch.words.begin(), scratch.words.end());
  const auto end = std::unique(scratch.words.begin(), scratch.words.end());
  for (auto key = scratch.words.begin(); key != end; ++key) {
    if (!std::binary_search(keys_.begin(), keys_.end(), *key)) ++added;
  }
  return added;
}

}  // namespace tactex::estimation
