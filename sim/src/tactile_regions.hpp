// Connected regions of undecided pixels in a tactile map, by runs: each row's runs of
// undecided pixels are joined to the overlapping runs of the row above (4-connectivity) with
// a union-find, so a region costs one decision however many pixels it has. Private to sim/.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace tactex::sim::detail {

class RegionFiller {
 public:
  RegionFiller(int rows, int cols) : rows_(rows), cols_(cols) {
    runs_.reserve(static_cast<std::size_t>(rows) * (cols / 2 + 1));
    row_begin_.resize(rows + 1);
  }

  // `values` is rows x cols, row-major; NaN marks an undecided pixel. Every region of
  // undecided pixels gets the value decide(row, col) returns for one of its pixels.
  template <typename Decide>
  void fill(std::vector<double>& values, Decide&& decide) {
    collectRuns(values);
    joinRows();
    for (std::size_t i = 0; i < runs_.size(); ++i) {
      Run& root = runs_[find(static_cast<int>(i))];
      if (!root.decided) {
        root.value = decide(root.row, root.first);
        root.decided = true;
      }
      const Run& run = runs_[i];
      double* row = values.data() + static_cast<std::size_t>(run.row) * cols_;
      for (int col = run.first; col <= run.last; ++col)
        row[col] = root.value;
    }
  }

 private:
  struct Run {
    int row, first, last;
    int parent;
    bool decided = false;
    double value = 0.0;
  };

  void collectRuns(const std::vector<double>& values) {
    runs_.clear();
    for (int row = 0; row < rows_; ++row) {
      row_begin_[row] = static_cast<int>(runs_.size());
      const double* pixels = values.data() + static_cast<std::size_t>(row) * cols_;
      int col = 0;
      while (col < cols_) {
        if (!std::isnan(pixels[col])) {
          ++col;
          continue;
        }
        const int first = col;
        while (col < cols_ && std::isnan(pixels[col]))
          ++col;
        runs_.push_back(Run{row, first, col - 1, static_cast<int>(runs_.size())});
      }
    }
    row_begin_[rows_] = static_cast<int>(runs_.size());
  }

  // Unites each run with the runs of the previous row whose columns overlap it.
  void joinRows() {
    for (int row = 1; row < rows_; ++row) {
      int above = row_begin_[row - 1];
      const int above_end = row_begin_[row];
      for (int i = row_begin_[row]; i < row_begin_[row + 1]; ++i) {
        while (above < above_end && runs_[above].last < runs_[i].first)
          ++above;
        for (int j = above; j < above_end && runs_[j].first <= runs_[i].last; ++j)
          unite(i, j);
      }
    }
  }

  int find(int i) {
    while (runs_[i].parent != i) {
      runs_[i].parent = runs_[runs_[i].parent].parent;
      i = runs_[i].parent;
    }
    return i;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) runs_[std::max(a, b)].parent = std::min(a, b);
  }

  int rows_, cols_;
  std::vector<Run> runs_;
  std::vector<int> row_begin_;
};

}  // namespace tactex::sim::detail
