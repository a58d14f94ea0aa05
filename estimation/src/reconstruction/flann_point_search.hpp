// A k-d tree for PCL's registration that asks FLANN one query at a time. pcl::search::KdTree
// goes through FLANN's batch knnSearch, which opens an OpenMP parallel region for every query
// even on one thread; at a few hundred points per registration, libgomp's team set-up and its
// futex wake-ups dominate an ICP between neighbouring maps (README: Performance). Same tree
// (FLANN's single k-d tree, 15 points per leaf, as PCL builds it), same approximate search.
#pragma once

#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <memory>
#include <string>
#include <vector>

namespace tactex::estimation::detail {

// A pcl::search::KdTree, because that is the type PCL's registration takes; its own FLANN tree
// stays empty, every search it serves goes to this one.
class FlannPointSearch : public pcl::search::KdTree<pcl::PointNormal> {
 public:
  using Ptr = std::shared_ptr<FlannPointSearch>;

  using pcl::search::KdTree<pcl::PointNormal>::nearestKSearch;
  using pcl::search::KdTree<pcl::PointNormal>::radiusSearch;

  FlannPointSearch();
  ~FlannPointSearch() override;

  // Neighbours within (1 + epsilon) of the nearest distance are accepted (FLANN's eps).
  void setEpsilon(float epsilon);  // hides KdTree::setEpsilon (not virtual)

  void setInputCloud(const PointCloudConstPtr& cloud,
                     const IndicesConstPtr& indices = IndicesConstPtr()) override;

  int nearestKSearch(const pcl::PointNormal& point, int k, pcl::Indices& k_indices,
                     std::vector<float>& k_sqr_distances) const override;

  int radiusSearch(const pcl::PointNormal& point, double radius, pcl::Indices& k_indices,
                   std::vector<float>& k_sqr_distances, unsigned int max_nn = 0) const override;

 private:
  struct Index;  // FLANN's tree and its data, kept out of this header
  std::unique_ptr<Index> index_;
};

}  // namespace tactex::estimation::detail
