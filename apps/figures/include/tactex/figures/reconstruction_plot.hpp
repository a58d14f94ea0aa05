// A reconstructed point cloud over the truth it should reproduce, as orthographic projections
// side by side, each point coloured by its distance to the truth.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "tactex/figures/figure_size.hpp"

namespace tactex::figures {

// Which plane a panel shows: kXZ has x across and z up, and so on.
enum class Projection { kXY, kXZ, kYZ };

struct ReconstructionFigure {
  std::string title;
  Eigen::Matrix3Xd reconstructed_m;   // the reconstructed points (m)
  Eigen::Matrix3Xd truth_vertices_m;  // the truth in the same frame (m)
  // Triangles over truth_vertices_m (the true surface); with no columns the truth is the point
  // set truth_vertices_m itself.
  Eigen::Matrix3Xi truth_faces;
  std::vector<Projection> projections = {Projection::kXY, Projection::kXZ, Projection::kYZ};
};

// Writes `figure` as a PNG of `size`: one panel per projection at one common scale (mm, equal
// on both axes), the truth in grey under the points, the points coloured by distance to the
// truth (distanceToMesh or distanceToPoints, truth_distance.hpp) with a colour bar in mm, and a
// legend. Throws std::invalid_argument naming the field for no reconstructed points, no truth,
// a face index out of range, a non-finite coordinate, no or repeated projections, or an
// unusable size or path.
void writeReconstructionFigure(const ReconstructionFigure& figure, const std::string& png_path,
                               const FigureSize& size = {1500, 620});

}  // namespace tactex::figures
