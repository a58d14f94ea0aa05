#include "tactex/sim/object_generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/sim/canonical_objects.hpp"

namespace tactex::sim {
namespace {

constexpr double kMm = 1e-3;

Primitive makePrimitive(PrimitiveKind kind, const Eigen::Vector3d& size, double rounding = 0.0) {
  Primitive primitive;
  primitive.kind = kind;
  primitive.size = size;
  primitive.rounding = rounding;
  return primitive;
}

TEST(ObjectPrimitives, SignedDistancesOfKnownPoints) {
  const Primitive box = makePrimitive(PrimitiveKind::kBox, {0.01, 0.02, 0.03});
  EXPECT_NEAR(box.signedDistance({0.0, 0.0, 0.0}), -0.01, 1e-15);
  EXPECT_NEAR(box.signedDistance({0.015, 0.0, 0.0}), 0.005, 1e-15);
  EXPECT_NEAR(box.signedDistance({0.013, 0.024, 0.0}), 0.005, 1e-15);  // 3-4-5 off a corner edge

  const Primitive rounded = makePrimitive(PrimitiveKind::kRoundedBox, {0.01, 0.01, 0.01}, 0.002);
  EXPECT_NEAR(rounded.signedDistance({0.01, 0.0, 0.0}), 0.0, 1e-15);
  // The corner is cut to a sphere of radius 2 mm about (8, 8, 8) mm.
  EXPECT_NEAR(rounded.signedDistance({0.01, 0.01, 0.01}), std::sqrt(3.0) * 0.002 - 0.002, 1e-12);

  const Primitive sphere = makePrimitive(PrimitiveKind::kSphere, Eigen::Vector3d::Constant(0.01));
  EXPECT_NEAR(sphere.signedDistance({0.0, 0.03, 0.0}), 0.02, 1e-15);

  const Primitive cylinder = makePrimitive(PrimitiveKind::kCylinder, {0.01, 0.01, 0.02});
  EXPECT_NEAR(cylinder.signedDistance({0.0, 0.0, 0.025}), 0.005, 1e-15);
  EXPECT_NEAR(cylinder.signedDistance({0.0, 0.013, 0.0}), 0.003, 1e-15);

  const Primitive capsule = makePrimitive(PrimitiveKind::kCapsule, {0.005, 0.005, 0.01});
  EXPECT_NEAR(capsule.signedDistance({0.0, 0.0, 0.02}), 0.005, 1e-15);  // beyond the cap

  const Primitive ellipsoid = makePrimitive(PrimitiveKind::kEllipsoid, {0.01, 0.02, 0.03});
  EXPECT_NEAR(ellipsoid.signedDistance({0.0, 0.02, 0.0}), 0.0, 1e-15);
  EXPECT_LT(ellipsoid.signedDistance({0.009, 0.0, 0.0}), 0.0);
  EXPECT_GT(ellipsoid.signedDistance({0.0, 0.0, 0.031}), 0.0);
}

TEST(ObjectPrimitives, PosedPrimitiveBoundsContainTheSurface) {
  Primitive box = makePrimitive(PrimitiveKind::kBox, {0.01, 0.005, 0.02});
  box.pose = Eigen::Translation3d(0.01, 0.0, -0.02) *
             Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 1, 0).normalized());
  const Eigen::AlignedBox3d bounds = box.bounds();
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1 ? 1 : -1) * 0.01, (i & 2 ? 1 : -1) * 0.005,
                                 (i & 4 ? 1 : -1) * 0.02);
    const Eigen::Vector3d world = box.pose * corner;
    EXPECT_NEAR(box.signedDistance(world), 0.0, 1e-12);
    EXPECT_TRUE(bounds.exteriorDistance(world) < 1e-12);
  }
}

TEST(ObjectGenerator, SameSeedSameMeshOtherSeedOtherMesh) {
  const geometry::TriangleMesh first = generateObject(42);
  const geometry::TriangleMesh again = generateObject(42);
  ASSERT_EQ(first.vertexCount(), again.vertexCount());
  ASSERT_EQ(first.faceCount(), again.faceCount());
  EXPECT_EQ(first.faces, again.faces);
  EXPECT_EQ(first.vertices, again.vertices);
  const geometry::TriangleMesh other = generateObject(43);
  EXPECT_FALSE(other.vertexCount() == first.vertexCount() && other.vertices == first.vertices);
}

TEST(ObjectGenerator, DrawsAreUniformOverKindsAndCounts) {
  std::mt19937_64 rng(9);
  std::set<PrimitiveKind> kinds;
  std::set<std::size_t> counts;
  for (int i = 0; i < 200; ++i) {
    const ObjectSpec spec = drawObjectSpec(rng);
    counts.insert(spec.primitives.size());
    for (const Primitive& primitive : spec.primitives)
      kinds.insert(primitive.kind);
    // Every later primitive overlaps the union before it: the point 0.6 half lengths back
    // from its centre is inside both.
    for (std::size_t p = 1; p < spec.primitives.size(); ++p) {
      const Primitive& arm = spec.primitives[p];
      const Eigen::Vector3d anchor =
          arm.pose.translation() - 0.6 * arm.size.z() * arm.pose.linear().col(2);
      ObjectSpec before;
      before.primitives.assign(spec.primitives.begin(), spec.primitives.begin() + p);
      EXPECT_LT(before.signedDistance(anchor), 0.0);
      EXPECT_LT(arm.signedDistance(anchor), 0.0);
    }
  }
  EXPECT_EQ(kinds.size(), 6u);
  EXPECT_EQ(counts, (std::set<std::size_t>{1, 2, 3}));
}

// Closed, genus 0, at most 50 mm wide, origin at the volume centroid, moderate face count.
class GeneratedMesh : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(GeneratedMesh, IsAClosedGenusZeroSolidWithinTheSizeLimit) {
  const ObjectGeneratorOptions options;
  const geometry::TriangleMesh mesh = generateObject(GetParam(), options);
  const geometry::MeshTopology topology = geometry::analyzeTopology(mesh);
  EXPECT_EQ(topology.boundary_edges, 0);
  EXPECT_EQ(topology.non_manifold_edges, 0);
  EXPECT_EQ(topology.inconsistent_edges, 0);
  EXPECT_EQ(topology.degenerate_faces, 0);
  EXPECT_EQ(topology.euler_characteristic, 2);
  EXPECT_NO_THROW(geometry::requireClosedManifold(mesh, "generated"));
  EXPECT_LE(widestExtent(mesh), options.max_extent * (1.0 + 1e-9));
  EXPECT_GT(widestExtent(mesh), 10 * kMm);
  EXPECT_LT(mesh.volumeCentroid().norm(), 1e-9);
  EXPECT_NEAR(windingNumber(mesh, Eigen::Vector3d::Zero()), 1.0, 1e-9);  // the centroid is inside
  EXPECT_GT(mesh.volume(), 0.0);
  EXPECT_GE(mesh.faceCount(), static_cast<int>(0.7 * options.target_faces));
  EXPECT_LE(mesh.faceCount(), static_cast<int>(1.3 * options.target_faces));
}

INSTANTIATE_TEST_SUITE_P(RandomSeeds, GeneratedMesh, ::testing::Range<std::uint64_t>(100, 130));

TEST(ObjectGenerator, MeshFollowsTheSignedDistanceZeroSet) {
  // A single box, unscaled: every vertex within a fraction of the grid step of the surface.
  ObjectSpec spec;
  spec.primitives.push_back(makePrimitive(PrimitiveKind::kBox, {0.015, 0.01, 0.008}));
  const ObjectGeneratorOptions options;
  const geometry::TriangleMesh mesh = meshObjectSpec(spec, options);
  double worst = 0.0;
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    worst = std::max(worst, std::abs(spec.signedDistance(mesh.vertices.col(v))));
  }
  EXPECT_LT(worst, options.grid_spacing);
  // Edges and corners are rounded by about a grid step, so the volume is slightly below
  // 30 x 20 x 16 mm^3.
  EXPECT_NEAR(mesh.volume(), 0.03 * 0.02 * 0.016, 0.03 * 0.03 * 0.02 * 0.016);
}

TEST(ObjectGenerator, WindingNumberIsOneInsideAndZeroOutside) {
  // A 30 x 20 x 16 mm box about the origin: inside and outside, 0.1 mm from a face.
  const geometry::TriangleMesh box = geometry::boxMesh(Eigen::Vector3d(0.03, 0.02, 0.016));
  EXPECT_NEAR(windingNumber(box, Eigen::Vector3d::Zero()), 1.0, 1e-12);
  EXPECT_NEAR(windingNumber(box, Eigen::Vector3d(0.0149, 0.0, 0.0)), 1.0, 1e-12);
  EXPECT_NEAR(windingNumber(box, Eigen::Vector3d(0.0151, 0.0, 0.0)), 0.0, 1e-12);
  EXPECT_NEAR(windingNumber(box, Eigen::Vector3d(0.0, 0.0, -0.05)), 0.0, 1e-12);
}

TEST(ObjectGenerator, AUShapedUnionHasItsCentroidOutsideTheSolid) {
  // Two 30 mm arms with a 16 mm gap between them, joined by a bar near one end: the volume
  // centroid (y = 2.3 mm) lies in the gap, 8 mm from each arm and 4.7 mm from the bar, and no
  // radius about it can describe the shape.
  ObjectSpec spec;
  Primitive arm = makePrimitive(PrimitiveKind::kBox, {0.004, 0.015, 0.004});
  arm.pose.translation() << -0.012, 0.0, 0.0;
  spec.primitives.push_back(arm);
  arm.pose.translation() << 0.012, 0.0, 0.0;
  spec.primitives.push_back(arm);
  Primitive bar = makePrimitive(PrimitiveKind::kBox, {0.016, 0.004, 0.004});
  bar.pose.translation() << 0.0, 0.011, 0.0;
  spec.primitives.push_back(bar);
  const geometry::TriangleMesh mesh = meshObjectSpec(spec);
  const Eigen::Vector3d centroid = mesh.volumeCentroid();
  EXPECT_GT(spec.signedDistance(centroid), 0.004);
  EXPECT_NEAR(windingNumber(mesh, centroid), 0.0, 1e-9);
}

TEST(ObjectGenerator, ADrawWhoseCentroidIsOutsideTheSolidIsDrawnAgain) {
  // Held-out task 1019's object before the rule: the first spec drawn from its sub-seed
  // (1019, 11) meshes into a closed genus-0 solid whose volume centroid lies outside it.
  std::mt19937_64 rng = taskGenerator(1019, 11);
  const ObjectSpec first = drawObjectSpec(rng);
  const geometry::TriangleMesh bent = meshObjectSpec(first);
  EXPECT_LT(windingNumber(bent, bent.volumeCentroid()), 0.5);
  // drawObject from the same generator refuses it and returns a later draw.
  std::mt19937_64 again = taskGenerator(1019, 11);
  const GeneratedObject object = drawObject(again);
  EXPECT_NEAR(windingNumber(object.mesh, Eigen::Vector3d::Zero()), 1.0, 1e-9);
  EXPECT_NE(object.spec.primitives.size(), first.primitives.size());
  // With a single draw allowed there is nothing else to return.
  ObjectGeneratorOptions one_draw;
  one_draw.max_draws = 1;
  std::mt19937_64 once = taskGenerator(1019, 11);
  try {
    (void)drawObject(once, one_draw);
    FAIL() << "the bent draw was accepted";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("centroid outside the solid"), std::string::npos)
        << error.what();
  }
}

TEST(ObjectGenerator, InvalidOptionsAreRejected) {
  std::mt19937_64 rng(1);
  ObjectGeneratorOptions options;
  options.min_half_extent = 0.03;
  EXPECT_THROW((void)drawObjectSpec(rng, options), std::invalid_argument);
  EXPECT_THROW((void)meshObjectSpec(ObjectSpec{}, ObjectGeneratorOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace tactex::sim
