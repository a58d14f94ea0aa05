// FLANN's tree code (copy and serialization, instantiated here) trips GCC's
// -Wnull-dereference after inlining; the warning is about the library's code, not this file.
#pragma GCC diagnostic ignored "-Wnull-dereference"

#include "flann_point_search.hpp"

#include <algorithm>
#include <cmath>
#include <flann/flann.hpp>
#include <limits>

namespace tactex::estimation::detail {

struct FlannPointSearch::Index {
  using Tree = flann::KDTreeSingleIndex<flann::L2_Simple<float>>;
  std::vector<float> coordinates;         // x, y, z per point: the tree's data
  std::vector<pcl::index_t> cloud_index;  // tree row -> index into the input cloud
  std::unique_ptr<Tree> tree;
  flann::SearchParams params;
};

namespace {

constexpr int kPointsPerLeaf = 15;

template <typename ResultSet>
int copyResults(ResultSet& result, const std::vector<pcl::index_t>& cloud_index, std::size_t count,
                pcl::Indices& k_indices, std::vector<float>& k_sqr_distances) {
  std::vector<std::size_t> rows(count);
  k_sqr_distances.resize(count);
  result.copy(rows.data(), k_sqr_distances.data(), count, true);
  k_indices.resize(count);
  for (std::size_t i = 0; i < count; ++i)
    k_indices[i] = cloud_index[rows[i]];
  return static_cast<int>(count);
}

}  // namespace

FlannPointSearch::FlannPointSearch()
    : pcl::search::KdTree<pcl::PointNormal>(true), index_(std::make_unique<Index>()) {
  index_->params.checks = -1;  // unlimited: exact up to epsilon, as PCL's KdTreeFLANN searches
  index_->params.eps = 0.0F;
  index_->params.sorted = true;
}

FlannPointSearch::~FlannPointSearch() = default;

void FlannPointSearch::setEpsilon(float epsilon) {
  index_->params.eps = epsilon;
}

void FlannPointSearch::setInputCloud(const PointCloudConstPtr& cloud,
                                     const IndicesConstPtr& indices) {
  input_ = cloud;
  indices_ = indices;
  Index& index = *index_;
  index.coordinates.clear();
  index.cloud_index.clear();
  index.tree.reset();
  if (!cloud) return;
  auto add = [&](pcl::index_t i) {
    const pcl::PointNormal& p = (*cloud)[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return;
    index.coordinates.insert(index.coordinates.end(), {p.x, p.y, p.z});
    index.cloud_index.push_back(i);
  };
  if (indices) {
    for (pcl::index_t i : *indices)
      add(i);
  } else {
    for (pcl::index_t i = 0; i < static_cast<pcl::index_t>(cloud->size()); ++i)
      add(i);
  }
  if (index.cloud_index.empty()) return;
  const flann::Matrix<float> data(index.coordinates.data(), index.cloud_index.size(), 3);
  index.tree = std::make_unique<Index::Tree>(data, flann::KDTreeSingleIndexParams(kPointsPerLeaf));
  index.tree->buildIndex();
}

int FlannPointSearch::nearestKSearch(const pcl::PointNormal& point, int k, pcl::Indices& k_indices,
                                     std::vector<float>& k_sqr_distances) const {
  k_indices.clear();
  k_sqr_distances.clear();
  const Index& index = *index_;
  if (!index.tree || k <= 0) return 0;
  const std::size_t wanted =
      std::min<std::size_t>(static_cast<std::size_t>(k), index.cloud_index.size());
  flann::KNNSimpleResultSet<float> result(wanted);
  const float query[3] = {point.x, point.y, point.z};
  index.tree->findNeighbors(result, query, index.params);
  return copyResults(result, index.cloud_index, std::min(wanted, result.size()), k_indices,
                     k_sqr_distances);
}

int FlannPointSearch::radiusSearch(const pcl::PointNormal& point, double radius,
                                   pcl::Indices& k_indices, std::vector<float>& k_sqr_distances,
                                   unsigned int max_nn) const {
  k_indices.clear();
  k_sqr_distances.clear();
  const Index& index = *index_;
  if (!index.tree) return 0;
  flann::RadiusResultSet<float> result(static_cast<float>(radius * radius));
  const float query[3] = {point.x, point.y, point.z};
  index.tree->findNeighbors(result, query, index.params);
  std::size_t count = result.size();
  if (max_nn > 0) count = std::min<std::size_t>(count, max_nn);
  return copyResults(result, index.cloud_index, count, k_indices, k_sqr_distances);
}

}  // namespace tactex::estimation::detail
