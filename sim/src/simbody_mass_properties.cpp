// Mass properties by the divergence theorem: the solid is the signed sum of the tetrahedra
// (origin, a, b, c) over all faces; each tetrahedron's second moment has a closed form.
#include "simbody_mass_properties.hpp"

#include <stdexcept>
#include <string>

namespace tactex::sim {

MeshMassProperties meshMassProperties(const geometry::TriangleMesh& mesh, double density) {
  if (!(density > 0.0)) {
    throw std::invalid_argument("meshMassProperties: density = " + std::to_string(density) +
                                ", expected > 0");
  }
  double volume = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second_moment = Eigen::Matrix3d::Zero();  // integral of p p^T dV
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f));
    const Eigen::Vector3d b = mesh.vertices.col(mesh.faces(1, f));
    const Eigen::Vector3d c = mesh.vertices.col(mesh.faces(2, f));
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    first_moment += v * (a + b + c) / 4.0;
    // For a tetrahedron with one vertex at the origin: V/20 (sum_i p_i p_i^T + s s^T), s = a+b+c.
    const Eigen::Vector3d s = a + b + c;
    second_moment +=
        v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (!(volume > 0.0)) {
    throw std::invalid_argument("meshMassProperties: enclosed volume = " + std::to_string(volume) +
                                " m^3, expected > 0 (closed, outward)");
  }
  MeshMassProperties props;
  props.mass = density * volume;
  props.centroid = first_moment / volume;
  const Eigen::Matrix3d central =
      density * (second_moment - volume * props.centroid * props.centroid.transpose());
  props.inertia_about_centroid =
      central.trace() * Eigen::Matrix3d::Identity() - central;  // I = tr(C) 1 - C
  return props;
}

}  // namespace tactex::sim
