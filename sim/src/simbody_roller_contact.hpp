// Roller - object contact for the Simbody world: the roller's gel surface as a finite cylinder
// against the object's triangle mesh. Simbody ships no tracker for a cylinder and a mesh, and its
// Cylinder geometry is infinite along its axis; this tracker finds the mesh faces whose centroids
// lie inside the roller's finite cylinder and hands them to Simbody as a TriangleMeshContact, so
// the compliant contact subsystem's elastic-foundation model computes the forces (each face a
// spring pressed radially out of the cylinder, with Simbody's friction) exactly as it does for
// a sphere and a mesh. Private to the simulator.
#pragma once

#include <Simbody.h>

namespace tactex::sim {

// One tracker serves every roller of the model, so every ContactGeometry::Cylinder in the system
// is taken to be a roller of this length, centred on its frame's origin, axis along its z.
class RollerMeshTracker final : public SimTK::ContactTracker {
 public:
  explicit RollerMeshTracker(double roller_length);

  // surface1 is the roller (ContactGeometry::Cylinder), surface2 the object's mesh; only
  // penetration is tracked (cutoff 0), as Simbody's own mesh trackers do.
  bool trackContact(const SimTK::Contact& prior, const SimTK::Transform& X_GR,
                    const SimTK::ContactGeometry& roller, const SimTK::Transform& X_GM,
                    const SimTK::ContactGeometry& mesh, SimTK::Real cutoff,
                    SimTK::Contact& current) const override;

 private:
  double half_length_;
};

}  // namespace tactex::sim
