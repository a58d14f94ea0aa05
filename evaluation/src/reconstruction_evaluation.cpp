// EVALUATION code: reads the simulator's truth, after the reconstruction is done (see the
// header). PCL does the alignment (ICP) and the nearest-neighbour search.
#include "tactex/evaluation/reconstruction_evaluation.hpp"

#include <pcl/console/print.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "tactex/evaluation/campaign_statistics.hpp"
#include "tactex/evaluation/grasp_grid.hpp"
#include "tactex/geometry/so3.hpp"

namespace tactex::evaluation {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Clock = std::chrono::steady_clock;

constexpr float kAlignmentVoxel = 5e-4F;  // m, the truth's thinning for the alignment

// ICP reports a seed that finds too few correspondences on the console; here that is an
// outcome (the seed loses to the others), so PCL's console stays quiet unless the user asks
// for it through PCL's own switch.
void quietPcl() {
  static const bool quiet = [] {
    if (std::getenv("PCL_VERBOSITY_LEVEL") != nullptr) return false;
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    return true;
  }();
  static_cast<void>(quiet);
}

Cloud::Ptr toCloud(const Eigen::Matrix3Xd& points) {
  auto cloud = std::make_shared<Cloud>();
  cloud->resize(static_cast<std::size_t>(points.cols()));
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    (*cloud)[static_cast<std::size_t>(i)] =
        pcl::PointXYZ(static_cast<float>(points(0, i)), static_cast<float>(points(1, i)),
                      static_cast<float>(points(2, i)));
  }
  return cloud;
}

// Distance of every column of `points` to the nearest point of the tree's cloud.
Eigen::VectorXd nearestDistances(const pcl::KdTreeFLANN<pcl::PointXYZ>& tree,
                                 const Eigen::Matrix3Xd& points) {
  Eigen::VectorXd distances(points.cols());
  pcl::Indices index(1);
  std::vector<float> squared(1);
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const pcl::PointXYZ query(static_cast<float>(points(0, i)), static_cast<float>(points(1, i)),
                              static_cast<float>(points(2, i)));
    tree.nearestKSearch(query, 1, index, squared);
    // The tree's points are floats: recompute in double from the matched point, so an exact
    // match gives 0 rather than float rounding.
    const pcl::PointXYZ& match = tree.getInputCloud()->points[static_cast<std::size_t>(index[0])];
    distances[i] = (points.col(i) - Eigen::Vector3d(match.x, match.y, match.z)).norm();
  }
  return distances;
}

double median(const Eigen::VectorXd& values) {
  return quantile(std::vector<double>(values.data(), values.data() + values.size()), 0.5);
}

Eigen::Isometry3d nearestRigid(const Eigen::Matrix4d& matrix) {
  Eigen::Isometry3d result(matrix);
  result.linear() = Eigen::Quaterniond(result.linear()).normalized().toRotationMatrix();
  return result;
}

// The true object rotation about the roll axis (hand y) from frame `from` to frame `to`: the
// sum of the per-frame increments, so that a full turn reads 2 pi and not 0.
struct SwingTwist {
  double swing = 0.0;  // rad, the rotation left once the twist is taken out
  double twist = 0.0;  // rad, the size of the turn about the axis
};

// Swing-twist decomposition of `rotation` about the unit `axis`.
SwingTwist splitAbout(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& axis) {
  const Eigen::Quaterniond q(rotation);
  const double along = q.vec().dot(axis);
  SwingTwist split;
  if (std::hypot(q.w(), along) < 1e-12) {  // a half turn about an axis across: no twist
    split.swing = M_PI;
    return split;
  }
  const Eigen::Quaterniond twist =
      Eigen::Quaterniond(q.w(), along * axis.x(), along * axis.y(), along * axis.z()).normalized();
  split.twist = Eigen::AngleAxisd(twist).angle();
  split.swing = Eigen::AngleAxisd(q * twist.conjugate()).angle();
  return split;
}

double trueTurn(const SectionRollTruth& truth, std::size_t from, std::size_t to) {
  double turned = 0.0;
  for (std::size_t f = from + 1; f <= to; ++f) {
    const Eigen::Matrix3d step =
        truth.object_in_hand[f].linear() * truth.object_in_hand[f - 1].linear().transpose();
    turned += geometry::logMap<double>(step).y();
  }
  return std::abs(turned);
}

void requireTruthMatches(const char* caller, const std::vector<estimation::FrameRecord>& frames,
                         const SectionRollTruth& truth) {
  if (frames.size() != truth.object_in_hand.size() ||
      truth.contact_offsets.size() != truth.object_in_hand.size() + 1 ||
      truth.times.size() != truth.object_in_hand.size()) {
    throw std::invalid_argument(std::string(caller) + ": " + std::to_string(frames.size()) +
                                " frame records against a truth of " +
                                std::to_string(truth.object_in_hand.size()) + " frames");
  }
  for (std::size_t f = 0; f < frames.size(); ++f) {
    if (frames[f].time != truth.times[f]) {
      throw std::invalid_argument(std::string(caller) + ": frame record " + std::to_string(f) +
                                  " at t = " + std::to_string(frames[f].time) +
                                  " s, the truth's at " + std::to_string(truth.times[f]) + " s");
    }
  }
}

// Frame index of every keyframe.
std::vector<std::size_t> keyframeFrames(const std::vector<estimation::FrameRecord>& frames) {
  std::vector<std::size_t> of_keyframe;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const int k = frames[f].keyframe;
    if (k < 0) continue;
    if (static_cast<std::size_t>(k) >= of_keyframe.size()) {
      of_keyframe.resize(static_cast<std::size_t>(k) + 1, frames.size());
    }
    of_keyframe[static_cast<std::size_t>(k)] = f;
  }
  return of_keyframe;
}

std::size_t frameOf(const std::vector<std::size_t>& of_keyframe, int keyframe,
                    std::size_t frame_count) {
  if (keyframe < 0 || static_cast<std::size_t>(keyframe) >= of_keyframe.size() ||
      of_keyframe[static_cast<std::size_t>(keyframe)] == frame_count) {
    throw std::invalid_argument("checkClosures: no frame record holds keyframe " +
                                std::to_string(keyframe));
  }
  return of_keyframe[static_cast<std::size_t>(keyframe)];
}

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

void TruthComparisonOptions::validate() const {
  const auto positive = [](const char* name, double value) {
    if (!(std::isfinite(value) && value > 0.0)) {
      std::ostringstream message;
      message << "TruthComparisonOptions." << name << " = " << value << ", expected > 0";
      throw std::invalid_argument(message.str());
    }
  };
  const auto share = [](const char* name, double value) {
    if (!(value >= 0.0 && value <= 1.0)) {
      std::ostringstream message;
      message << "TruthComparisonOptions." << name << " = " << value << ", expected in [0, 1]";
      throw std::invalid_argument(message.str());
    }
  };
  positive("beyond_distance", beyond_distance);
  if (alignment_distances.empty()) {
    throw std::invalid_argument("TruthComparisonOptions.alignment_distances: no ICP pass");
  }
  for (double distance : alignment_distances)
    positive("alignment_distances[]", distance);
  if (alignment_iterations < 1) {
    throw std::invalid_argument("TruthComparisonOptions.alignment_iterations = " +
                                std::to_string(alignment_iterations) + ", expected >= 1");
  }
  positive("full_turn_tolerance", full_turn_tolerance);
  positive("revisit_max_distance", revisit_max_distance);
  positive("hold_median", hold_median);
  share("hold_beyond_share", hold_beyond_share);
}

CloudComparison compareCloud(const Eigen::Matrix3Xd& reconstructed, const Eigen::Matrix3Xd& truth,
                             const std::vector<Eigen::Isometry3d>& seeds,
                             const TruthComparisonOptions& options) {
  options.validate();
  if (truth.cols() == 0) throw std::invalid_argument("compareCloud: the truth has no points");
  if (seeds.empty()) throw std::invalid_argument("compareCloud: no alignment seed");
  CloudComparison best;
  best.points = reconstructed.cols();
  if (reconstructed.cols() == 0) return best;
  quietPcl();

  const Cloud::Ptr target = toCloud(truth);
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(target);
  // A roll touches the same band frame after frame: tens of thousands of true contacts a
  // fraction of a pixel apart. ICP aligns onto them thinned to a voxel grid (its correspondences
  // change little), the distances are measured against all of them.
  auto thinned = std::make_shared<Cloud>();
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(target);
  grid.setLeafSize(kAlignmentVoxel, kAlignmentVoxel, kAlignmentVoxel);
  grid.filter(*thinned);
  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ, double> icp;
  icp.setInputSource(toCloud(reconstructed));
  icp.setInputTarget(thinned);
  // Converged when a step moves the cloud by under a micrometre (the epsilon bounds the squared
  // step), or the mean squared distance changes by less than a millionth of itself.
  icp.setTransformationEpsilon(1e-12);
  icp.setEuclideanFitnessEpsilon(1e-6);
  // Every seed, and every pass from it, is a candidate: a tight pass can also slide a cloud
  // whose errors exceed its distance onto the few points it still pairs (a sphere grown by
  // 2 mm against a 2 mm pass), so the candidate with the smallest median wins, not the last.
  const auto consider = [&](const Eigen::Matrix4d& candidate) {
    const Eigen::Isometry3d alignment = nearestRigid(candidate);
    const Eigen::VectorXd distances = nearestDistances(tree, alignment * reconstructed);
    const double m = median(distances);
    if (!(m >= best.median)) {  // also true while best.median is NaN
      best.median = m;
      best.truth_from_reconstruction = alignment;
      best.distances = distances;
    }
  };
  Cloud aligned;
  for (const Eigen::Isometry3d& seed : seeds) {
    Eigen::Matrix4d current = seed.matrix();
    consider(current);
    for (double distance : options.alignment_distances) {
      icp.setMaxCorrespondenceDistance(distance);
      icp.setMaximumIterations(options.alignment_iterations);
      icp.align(aligned, current);
      // A pass without enough correspondences leaves the estimate where it was.
      if (icp.hasConverged()) current = icp.getFinalTransformation();
      consider(current);
    }
  }
  const std::vector<double> values(best.distances.data(),
                                   best.distances.data() + best.distances.size());
  best.p90 = quantile(values, 0.9);
  best.beyond_share =
      static_cast<double>((best.distances.array() > options.beyond_distance).count()) /
      static_cast<double>(best.distances.size());
  pcl::KdTreeFLANN<pcl::PointXYZ> aligned_tree;
  aligned_tree.setInputCloud(toCloud(best.truth_from_reconstruction * reconstructed));
  const Eigen::VectorXd truth_distances = nearestDistances(aligned_tree, truth);
  best.coverage =
      static_cast<double>((truth_distances.array() <= options.beyond_distance).count()) /
      static_cast<double>(truth.cols());
  return best;
}

double orientationDrift(const Eigen::Isometry3d& estimated_start,
                        const Eigen::Isometry3d& true_start, const Eigen::Isometry3d& estimated_end,
                        const Eigen::Isometry3d& true_end) {
  const Eigen::Matrix3d start = true_start.linear().transpose() * estimated_start.linear();
  const Eigen::Matrix3d end = true_end.linear().transpose() * estimated_end.linear();
  return geometry::angularDistance(start, end);
}

bool holds(const CloudComparison& comparison, const TruthComparisonOptions& options) {
  return comparison.points > 0 && comparison.median <= options.hold_median &&
         comparison.beyond_share <= options.hold_beyond_share;
}

std::vector<ClosureCheck> checkClosures(const std::vector<estimation::LoopClosureRecord>& loops,
                                        const std::vector<estimation::FrameRecord>& frames,
                                        const SectionRollTruth& truth,
                                        const TruthComparisonOptions& options) {
  options.validate();
  requireTruthMatches("checkClosures", frames, truth);
  const std::vector<std::size_t> of_keyframe = keyframeFrames(frames);
  std::vector<ClosureCheck> checks;
  pcl::KdTreeFLANN<pcl::PointXYZ> surface;  // built when the first revisit needs it
  bool surface_built = false;
  for (const estimation::LoopClosureRecord& loop : loops) {
    ClosureCheck check;
    check.earlier = loop.earlier;
    check.later = loop.later;
    check.full_turn = loop.full_turn;
    check.registered = loop.status != estimation::RegistrationStatus::kRejected;
    check.in_graph = loop.in_graph;
    const std::size_t e = frameOf(of_keyframe, loop.earlier, frames.size());
    const std::size_t l = frameOf(of_keyframe, loop.later, frames.size());
    check.true_turn = trueTurn(truth, std::min(e, l), std::max(e, l));
    const Eigen::Isometry3d& true_earlier = truth.object_in_hand[e];
    const Eigen::Isometry3d& true_later = truth.object_in_hand[l];
    if (loop.full_turn) {
      // The closure tells the graph two things: the object turned 2 pi between the keyframes,
      // and its pose in the hand moved by what the closure measured (ICP's refinement of "back
      // where it was", or exactly that when ICP rejected it). It is false when either is wrong:
      // the pose alone cannot tell a full turn from a stall, and an object that tilted is not
      // back where it was unless the registration saw the tilt. A twist about the grasp axis
      // is kept apart: it leaves the contacts where they were, so the hypothesis leaves it to
      // the odometry (ReconstructorOptions::revolution_grasp_axis_sigma).
      check.pose_change = geometry::angularDistance(true_earlier.linear(), true_later.linear());
      const Eigen::Matrix3d miss = true_earlier.linear() * true_later.linear().transpose() *
                                   loop.earlier_from_later.linear().transpose();
      const SwingTwist split = splitAbout(miss, Eigen::Vector3d::UnitX());
      check.grasp_axis_twist = split.twist;
      check.full_turn_error = std::max(std::abs(check.true_turn - 2.0 * M_PI), split.swing);
      check.is_false = check.in_graph && check.full_turn_error > options.full_turn_tolerance;
    } else {
      const Eigen::Matrix3Xd later_contacts = truth.frameContacts(l);
      if (later_contacts.cols() > 0 && truth.contacts.cols() > 0) {
        if (!surface_built) {
          quietPcl();
          surface.setInputCloud(toCloud(truth.contacts));
          surface_built = true;
        }
        // Later's true contacts in its hand frame, through the measurement into the earlier
        // hand frame, back into the object frame with the earlier true pose.
        const Eigen::Isometry3d placed =
            true_earlier.inverse() * loop.earlier_from_later * true_later;
        check.revisit_distance = median(nearestDistances(surface, placed * later_contacts));
        check.is_false = check.in_graph && check.revisit_distance > options.revisit_max_distance;
      }
    }
    checks.push_back(check);
  }
  return checks;
}

ReconstructionEvaluation evaluateReconstruction(const sim::InsertionTask& task, int grasp,
                                                const ReconstructionSettings& settings) {
  settings.comparison.validate();
  SectionRollSpec spec;
  spec.world = settings.world;
  spec.object_in_hand = initialGraspInHand(grasp);  // throws for a grasp out of range
  spec.seconds = settings.seconds;
  spec.roll_rate = settings.roll_rate;
  spec.grip_squeeze = settings.grip_squeeze;
  estimation::ReconstructorOptions::parameters().validate(settings.reconstructor);

  ReconstructionEvaluation result;
  result.grasp = grasp;
  const Eigen::Vector3d axis = graspSectionAxis(grasp);
  result.grasp_polar = std::acos(std::clamp(axis.z(), -1.0, 1.0));
  result.grasp_azimuth = std::atan2(axis.y(), axis.x());

  auto started = Clock::now();
  const SectionRoll roll = rollSection(task, spec);
  result.roll_seconds = secondsSince(started);

  // The robot side: frames and the gripper model only, as `tactex reconstruct --frames`.
  started = Clock::now();
  const estimation::FrameReconstruction reconstruction =
      estimation::reconstructFromFrames(roll.frames, roll.model, settings.reconstructor);
  result.reconstruction_seconds = secondsSince(started);
  result.frames = static_cast<int>(roll.frames.size());
  result.keyframes = static_cast<int>(reconstruction.keyframe_poses.size());

  // ---- the truth, now that the reconstruction is done ----
  started = Clock::now();
  const SectionRollTruth& truth = roll.truth;
  if (!truth.object_in_hand.empty())
    result.true_turn = trueTurn(truth, 0, truth.object_in_hand.size() - 1);
  if (result.keyframes > 0 && truth.contacts.cols() > 0) {
    requireTruthMatches("evaluateReconstruction", reconstruction.frames, truth);
    const std::vector<std::size_t> of_keyframe = keyframeFrames(reconstruction.frames);
    // Seeds: what each of a few keyframes says about the reconstruction's frame (the truth's
    // pose in the hand there against the estimate), so that a drifted start or end does not
    // decide the alignment alone.
    std::vector<Eigen::Isometry3d> seeds;
    for (double at : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const int k = static_cast<int>(std::lround(at * (result.keyframes - 1)));
      const std::size_t f = frameOf(of_keyframe, k, reconstruction.frames.size());
      seeds.push_back(truth.object_in_hand[f].inverse() *
                      reconstruction.keyframe_poses[static_cast<std::size_t>(k)]);
    }
    result.cloud = compareCloud(reconstruction.cloud, truth.contacts, seeds, settings.comparison);
    result.cloud_in_truth = result.cloud.truth_from_reconstruction * reconstruction.cloud;
    const auto true_at = [&](int keyframe) -> const Eigen::Isometry3d& {
      return truth.object_in_hand[frameOf(of_keyframe, keyframe, reconstruction.frames.size())];
    };
    result.drift =
        orientationDrift(reconstruction.keyframe_poses.front(), true_at(0),
                         reconstruction.keyframe_poses.back(), true_at(result.keyframes - 1));
    result.closures =
        checkClosures(reconstruction.loops, reconstruction.frames, truth, settings.comparison);
    result.keyframe_checks = checkKeyframes(reconstruction.keyframe_poses, reconstruction.frames,
                                            truth, result.cloud.truth_from_reconstruction);
  }
  for (const ClosureCheck& check : result.closures) {
    result.closures_in_graph += check.in_graph ? 1 : 0;
    result.false_closures += check.is_false ? 1 : 0;
  }
  result.holds = holds(result.cloud, settings.comparison);
  result.comparison_seconds = secondsSince(started);
  return result;
}

std::vector<KeyframeCheck> checkKeyframes(const std::vector<Eigen::Isometry3d>& keyframe_poses,
                                          const std::vector<estimation::FrameRecord>& frames,
                                          const SectionRollTruth& truth,
                                          const Eigen::Isometry3d& truth_from_reconstruction) {
  requireTruthMatches("checkKeyframes", frames, truth);
  const std::vector<std::size_t> of_keyframe = keyframeFrames(frames);
  std::vector<KeyframeCheck> checks;
  if (keyframe_poses.empty()) return checks;
  const std::size_t first_frame = frameOf(of_keyframe, 0, frames.size());
  for (std::size_t k = 0; k < keyframe_poses.size(); ++k) {
    const std::size_t f = frameOf(of_keyframe, static_cast<int>(k), frames.size());
    // The sensed points' true object frame -> where the aligned estimate puts them; the
    // identity for an exact pose.
    const Eigen::Isometry3d error =
        truth_from_reconstruction * keyframe_poses[k].inverse() * truth.object_in_hand[f];
    KeyframeCheck check;
    check.keyframe = static_cast<int>(k);
    check.time = truth.times[f];
    check.true_turn = trueTurn(truth, first_frame, f);
    check.rotation_error = Eigen::AngleAxisd(error.linear()).angle();
    check.centre_error = truth.object_in_hand[f].linear() * error.inverse().translation();
    const Eigen::Matrix3Xd contacts = truth.frameContacts(f);
    if (contacts.cols() > 0) {
      check.placement_error = median(((error * contacts) - contacts).colwise().norm().transpose());
    }
    checks.push_back(check);
  }
  return checks;
}

}  // namespace tactex::evaluation
