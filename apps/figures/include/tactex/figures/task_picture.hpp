// The picture of an insertion task: the object's silhouette seen along the insertion axis in
// its target orientation, with the hole's outline over it. What a person checks to see that
// the hole was made for this object.
#pragma once

#include <Eigen/Core>
#include <string>

#include "tactex/figures/figure_size.hpp"

namespace tactex::figures {

struct TaskPictureFigure {
  std::string title;
  // The object's mesh in the hole frame (m): x and y span the hole plane, z runs along the
  // insertion axis; the silhouette is the projection onto x-y.
  Eigen::Matrix3Xd vertices_m;
  Eigen::Matrix3Xi faces;  // vertex indices per triangle
  // The hole's outline in the same x-y plane (m), one closed polygon (last point joins the
  // first).
  Eigen::Matrix2Xd hole_outline_m;
};

// Writes `figure` as a PNG of `size`: filled silhouette, hole outline, the insertion axis as
// a cross at the origin, equal scale on both axes in mm, and a legend. Throws
// std::invalid_argument naming the field for no vertices or faces, a face index out of range,
// a hole outline of fewer than 3 points, a non-finite coordinate, or an unusable size or path.
void writeTaskPicture(const TaskPictureFigure& figure, const std::string& png_path,
                      const FigureSize& size = {800, 760});

}  // namespace tactex::figures
