// How far points lie from the truth they should reproduce: the true surface (a triangle mesh)
// or a set of true points. Units are those of the inputs.
#pragma once

#include <Eigen/Core>

namespace tactex::figures {

// Distance of every column of `points` to the nearest point of the surface made of `faces`
// (vertex indices into `vertices`). Throws std::invalid_argument for no vertices, no faces or
// a face index out of range.
[[nodiscard]] Eigen::VectorXd distanceToMesh(const Eigen::Matrix3Xd& points,
                                             const Eigen::Matrix3Xd& vertices,
                                             const Eigen::Matrix3Xi& faces);

// Distance of every column of `points` to the nearest column of `truth`. Throws
// std::invalid_argument when `truth` is empty.
[[nodiscard]] Eigen::VectorXd distanceToPoints(const Eigen::Matrix3Xd& points,
                                               const Eigen::Matrix3Xd& truth);

}  // namespace tactex::figures
