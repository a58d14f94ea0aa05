// A small closed test surface for the reconstruction figure and the truth distances: an
// octahedron with vertices at +-r on each axis (m).
#pragma once

#include <Eigen/Core>

namespace tactex::figures::testing {

struct TestMesh {
  Eigen::Matrix3Xd vertices;
  Eigen::Matrix3Xi faces;
};

inline TestMesh octahedron(double r) {
  TestMesh mesh;
  mesh.vertices.resize(3, 6);
  mesh.vertices << r, -r, 0, 0, 0, 0,  //
      0, 0, r, -r, 0, 0,               //
      0, 0, 0, 0, r, -r;
  mesh.faces.resize(3, 8);
  mesh.faces << 0, 2, 1, 3, 2, 0, 3, 1,  //
      2, 1, 3, 0, 0, 3, 1, 2,            //
      4, 4, 4, 4, 5, 5, 5, 5;
  return mesh;
}

}  // namespace tactex::figures::testing
