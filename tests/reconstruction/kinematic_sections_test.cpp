// The whole reconstruction on canonical objects in the kinematic simulator with 10% slip:
// three sections (roll a bit more than a revolution, pitch the object about the grasp axis,
// roll again), each closed by loop closure and pose-graph optimization, then the GP belief
// fitted to the merged cloud. The simulator's ground truth is used here only to measure: the
// rotation drift of the tracked pose against odometry alone, and the Chamfer distance between
// the GP mean surface and the true mesh over the region the rollers touched.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "reconstruction/synthetic_scene.hpp"
#include "tactex/estimation/belief/shape_belief.hpp"
#include "tactex/estimation/reconstruction/cloud_merge.hpp"
#include "tactex/estimation/reconstruction/tactile_reconstructor.hpp"
#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/kinematic_world.hpp"

namespace tactex::estimation {
namespace {

constexpr double kDegree = M_PI / 180.0;
constexpr double kPeriod = 0.01;     // s per frame
constexpr double kRollRate = M_PI;   // rad/s of both rollers
constexpr double kSqueeze = 0.005;   // m each finger setpoint lies inside its reading
constexpr double kPitchRate = 0.5;   // rad/s of both pitch joints while changing section
constexpr double kPitchStep = 0.55;  // rad between sections (~32 degrees)

// Distance from p to triangle (a, b, c): the closest point by the Voronoi regions of the
// triangle's vertices, edges and face (Ericson, Real-Time Collision Detection, 5.1.5).
double pointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return ap.norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  }
  const double denominator = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denominator) + ac * (vc * denominator))).norm();
}

double meshDistance(const geometry::TriangleMesh& mesh, const Eigen::Vector3d& p) {
  double best = INFINITY;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    best = std::min(best, pointTriangleDistance(p, mesh.vertices.col(mesh.faces(0, f)),
                                                mesh.vertices.col(mesh.faces(1, f)),
                                                mesh.vertices.col(mesh.faces(2, f))));
  }
  return best;
}

struct SectionDrift {
  double odometry = 0.0;  // rad, since the first frame
  double tracked = 0.0;   // rad, ICP + loop closure
  int loops = 0;
  bool closed = false;  // the reconstructor recognised the full turn while rolling
};

struct ObjectResult {
  std::vector<SectionDrift> sections;
  double chamfer = 0.0;        // m, symmetric mean over the scanned region
  double mean_to_mesh = 0.0;   // m, GP mean at the data directions -> true mesh
  double mesh_to_mean = 0.0;   // m, touched mesh vertices -> GP mean (radially)
  double cloud_to_mesh = 0.0;  // m, mean over the GP's points: how consistent the poses are
  int cloud_points = 0;
  int icp_keyframes = 0;
  int keyframes = 0;
};

class SectionScan {
 public:
  SectionScan(const sim::InsertionTask& task, const Eigen::Quaterniond& initial,
              const ReconstructorOptions& options = {})
      : world_(config(), task.mesh, initial),
        model_(world_.grasper().model()),
        reconstructor_(model_, options) {
    reconstructor_.addFrame(world_.grasper().latest());
    true_start_ = world_.oracle().objectInHand();
  }

  // The paper's protocol (Sec. III): roll until the loop closes, then change section. Here: until
  // the reconstructor recognises the full turn, then `overrun` rad more by odometry so that a
  // few keyframes close the loop; at most `limit` rad. Returns whether the turn was recognised.
  bool rollUntilClosed(double overrun, double limit) {
    robot::JointRates rates;
    rates.roll = {kRollRate, kRollRate};
    const double start = reconstructor_.turnedAngle();
    double until = start + limit;
    run(rates, [&] {
      if (reconstructor_.fullTurnDetected()) {
        until = std::min(until, reconstructor_.turnedAngle() + overrun);
      }
      return reconstructor_.turnedAngle() >= until;
    });
    return reconstructor_.fullTurnDetected();
  }

  void pitch(double angle) {
    robot::JointRates rates;
    rates.pitch = {kPitchRate, kPitchRate};
    const int frames = static_cast<int>(std::lround(angle / kPitchRate / kPeriod));
    int done = 0;
    run(rates, [&] { return ++done > frames; });
  }

  SectionDrift close() {
    SectionDrift drift;
    const Eigen::Isometry3d start = reconstructor_.keyframePoses().front();
    const Eigen::Isometry3d truth = world_.oracle().objectInHand();
    drift.odometry = test::rotationDrift(start, reconstructor_.odometryPose(), true_start_, truth);
    drift.loops = reconstructor_.closeRevolution().loop_closures;
    drift.tracked = test::rotationDrift(reconstructor_.keyframePoses().front(),
                                        reconstructor_.currentPose(), true_start_, truth);
    return drift;
  }

  const TactileReconstructor& reconstructor() const { return reconstructor_; }
  // Estimated object frame -> true object frame, through the first frame.
  Eigen::Isometry3d trueFromEstimated() const {
    return true_start_.inverse() * reconstructor_.keyframePoses().front();
  }
  const geometry::TriangleMesh& trueMesh() const { return world_.oracle().objectMesh(); }

 private:
  static sim::WorldConfig config() {
    sim::WorldConfig config;
    config.slip.fraction = 0.1;
    config.depth_noise_sigma = 2e-5;
    config.seed = 11;
    return config;
  }

  template <typename Done>
  void run(const robot::JointRates& rates, Done done) {
    robot::RollerGrasper& grasper = world_.grasper();
    grasper.commandJointRates(rates);
    while (!done()) {
      // Keep squeezing: each finger's setpoint stays kSqueeze inside its reading, so a lumpy
      // object that narrows as it turns stays gripped (placement setpoints let it go).
      for (robot::Side side : robot::kBothSides) {
        grasper.commandFingerSetpoint(side,
                                      grasper.latest().joints[robot::fingerJoint(side)] - kSqueeze);
      }
      reconstructor_.addFrame(grasper.step(kPeriod));
    }
    grasper.commandJointRates(robot::JointRates{});
  }

  sim::KinematicWorld world_;
  robot::GripperModel model_;
  TactileReconstructor reconstructor_;
  Eigen::Isometry3d true_start_;
};

ObjectResult scanObject(int index) {
  const sim::InsertionTask task = sim::canonicalTask(index);
  SectionScan scan(task, Eigen::Quaterniond::Identity());
  ObjectResult result;
  // Roll until the turn is recognised and a tenth of a revolution on; stop at 1.6 revolutions by
  // odometry (slip beyond 35% would be needed to not close by then).
  for (int section = 0; section < 3; ++section) {
    if (section > 0) scan.pitch(kPitchStep);
    const bool closed = scan.rollUntilClosed(0.1 * 2.0 * M_PI, 1.6 * 2.0 * M_PI);
    result.sections.push_back(scan.close());
    result.sections.back().closed = closed;
  }
  for (const FrameRecord& record : scan.reconstructor().frameRecords()) {
    if (record.keyframe >= 0) ++result.keyframes;
    if (record.use == FrameUse::kIcp || record.use == FrameUse::kIcpPartial) ++result.icp_keyframes;
  }

  // GP on a 3 mm voxel grid of the cloud (a few hundred points keep the fit short).
  const Eigen::Matrix3Xd cloud = voxelDownsample(scan.reconstructor().cloud(), 0.003);
  result.cloud_points = static_cast<int>(cloud.cols());
  ShapeBelief belief;
  std::mt19937_64 rng(5);
  belief.fit(cloud, rng);

  // Mean surface along the data directions, in the true object frame, to the mesh.
  const Eigen::Isometry3d true_from_estimated = scan.trueFromEstimated();
  const geometry::TriangleMesh& mesh = scan.trueMesh();
  Eigen::Matrix3Xd directions = cloud.colwise() - belief.centre();
  directions.colwise().normalize();
  Eigen::VectorXd mean, variance;
  belief.predict(directions, mean, variance);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < directions.cols(); ++i) {
    const Eigen::Vector3d surface = belief.centre() + mean[i] * directions.col(i);
    sum += meshDistance(mesh, true_from_estimated * surface);
  }
  result.mean_to_mesh = sum / directions.cols();
  double cloud_sum = 0.0;
  for (Eigen::Index i = 0; i < cloud.cols(); ++i) {
    cloud_sum += meshDistance(mesh, true_from_estimated * Eigen::Vector3d(cloud.col(i)));
  }
  result.cloud_to_mesh = cloud_sum / cloud.cols();

  // Mesh vertices in the scanned region (within 2 mm of the cloud) to the mean surface, along
  // their own ray from the belief's centre (radial distance: an upper bound of the distance).
  const Eigen::Isometry3d estimated_from_true = true_from_estimated.inverse();
  const double near = 0.002;
  double mesh_sum = 0.0;
  int touched = 0;
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    const Eigen::Vector3d q = estimated_from_true * mesh.vertices.col(v);
    if ((cloud.colwise() - q).colwise().squaredNorm().minCoeff() > near * near) continue;
    const Eigen::Vector3d ray = q - belief.centre();
    Eigen::VectorXd r, var;
    belief.predict(Eigen::Matrix3Xd(ray.normalized()), r, var);
    mesh_sum += std::abs(r[0] - ray.norm());
    ++touched;
  }
  result.mesh_to_mean = touched > 0 ? mesh_sum / touched : INFINITY;
  result.chamfer = 0.5 * (result.mean_to_mesh + result.mesh_to_mean);
  return result;
}

class KinematicSections : public testing::TestWithParam<int> {};

// Prints, per section, the rotation drift since the first frame of odometry alone and of
// ICP + loop closure (degrees), then the Chamfer distance of the GP mean to the mesh; the
// README's reconstruction text quotes a run. Objects 2-4 narrow past the placement squeeze as
// they turn and leave the grasp (the sim's KinematicCanonicalRoll test), so the scan servoes
// each finger kSqueeze inside its reading.
TEST_P(KinematicSections, LoopClosureBeatsOdometryAndTheMeanLiesOnTheMesh) {
  const ObjectResult result = scanObject(GetParam());
  for (std::size_t s = 0; s < result.sections.size(); ++s) {
    const SectionDrift& drift = result.sections[s];
    std::printf(
        "object %d section %zu: odometry drift %.2f deg, ICP + loop closure %.2f deg, %d loops\n",
        GetParam(), s, drift.odometry / kDegree, drift.tracked / kDegree, drift.loops);
    RecordProperty("section" + std::to_string(s) + "_odometry_drift_deg",
                   std::to_string(drift.odometry / kDegree));
    RecordProperty("section" + std::to_string(s) + "_icp_loop_drift_deg",
                   std::to_string(drift.tracked / kDegree));
  }
  std::printf(
      "object %d: %d/%d sequential-ICP keyframes, %d GP points (%.3f mm from the mesh), "
      "Chamfer %.3f mm "
      "(mean->mesh %.3f, mesh->mean %.3f)\n",
      GetParam(), result.icp_keyframes, result.keyframes, result.cloud_points,
      result.cloud_to_mesh * 1e3, result.chamfer * 1e3, result.mean_to_mesh * 1e3,
      result.mesh_to_mean * 1e3);
  RecordProperty("chamfer_mm", std::to_string(result.chamfer * 1e3));
  // Each section rolls a little more than a revolution; slip costs odometry about 10% of that
  // (and the drift adds up across sections).
  const SectionDrift& last = result.sections.back();
  EXPECT_GT(result.sections.front().odometry, 0.05 * 2.0 * M_PI);
  for (const SectionDrift& drift : result.sections) {
    EXPECT_LT(drift.tracked, 0.25 * drift.odometry);
    EXPECT_GT(drift.loops, 0);
    EXPECT_TRUE(drift.closed);
  }
  EXPECT_LT(last.tracked, 5.0 * kDegree);
  EXPECT_LT(result.chamfer, 0.002);
}

INSTANTIATE_TEST_SUITE_P(CanonicalObjects, KinematicSections, testing::Values(0, 1, 2));

// Closing the second section with one moving revolution moves only its own keyframes: the first
// section's poses stay bit for bit where its own closing put them
// (ReconstructorOptions::moving_revolutions; with 0 they move), the second section's own full turn
// is found and closed (every closure it records has a new later keyframe, and some full turn lies
// wholly in the new section), and the tracked drift stays a fraction of the odometry's.
TEST(KinematicSectionClosing, TheClosedSectionStaysAndTheNewTurnCloses) {
  ReconstructorOptions options;
  options.moving_revolutions = 1;
  SectionScan scan(sim::canonicalTask(0), Eigen::Quaterniond::Identity(), options);
  ASSERT_TRUE(scan.rollUntilClosed(0.1 * 2.0 * M_PI, 1.6 * 2.0 * M_PI));
  static_cast<void>(scan.close());
  const std::vector<Eigen::Isometry3d> settled = scan.reconstructor().keyframePoses();
  const std::size_t settled_loops = scan.reconstructor().loopClosures().size();
  const int first_new = static_cast<int>(settled.size());
  scan.pitch(kPitchStep);
  ASSERT_TRUE(scan.rollUntilClosed(0.1 * 2.0 * M_PI, 1.6 * 2.0 * M_PI));
  const SectionDrift second = scan.close();

  const std::vector<Eigen::Isometry3d> poses = scan.reconstructor().keyframePoses();
  ASSERT_GT(poses.size(), settled.size());
  for (std::size_t k = 0; k < settled.size(); ++k)
    EXPECT_TRUE(poses[k].matrix() == settled[k].matrix()) << "keyframe " << k << " moved";
  const std::vector<LoopClosureRecord>& loops = scan.reconstructor().loopClosures();
  ASSERT_GT(loops.size(), settled_loops);
  int new_turns = 0;
  for (std::size_t i = settled_loops; i < loops.size(); ++i) {
    EXPECT_GE(loops[i].later, first_new) << "closure " << i << " joins settled keyframes only";
    if (loops[i].full_turn && loops[i].in_graph && loops[i].earlier >= first_new) ++new_turns;
  }
  EXPECT_GT(new_turns, 0);
  EXPECT_GT(second.loops, 0);
  EXPECT_LT(second.tracked, 0.25 * second.odometry);
  std::printf(
      "two sections of object 0: %zu + %zu keyframes, %d new full turns, drift %.2f deg "
      "(odometry %.2f)\n",
      settled.size(), poses.size() - settled.size(), new_turns, second.tracked / kDegree,
      second.odometry / kDegree);
}

}  // namespace
}  // namespace tactex::estimation
