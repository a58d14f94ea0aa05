// EVALUATION code: it reads the simulator's ground truth, and only after the reconstruction is
// done. One case is one canonical object, one initial grasp of the paper's grid and one
// simulated world: roll one section (section_roll.hpp, what `tactex sim roll` records), feed
// the frames to the tactile reconstruction as `tactex reconstruct --frames` does
// (estimation::reconstructFromFrames), then judge the result against the truth:
//  - the cloud: after the best rigid alignment onto the true contacts (PCL ICP from several
//    seeds), per reconstructed point the distance to the nearest true contact (PCL kd-tree):
//    median, 90th percentile, share beyond 3 mm;
//  - the pose: the orientation drift of the estimated pose against the true pose from the
//    first keyframe to the last;
//  - the loop closures: each one the pose graph took, checked against the true poses.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <string>
#include <vector>

#include "tactex/estimation/reconstruction/reconstructor_options.hpp"
#include "tactex/estimation/reconstruction/tactile_reconstructor.hpp"
#include "tactex/evaluation/section_roll.hpp"
#include "tactex/sim/canonical_objects.hpp"

namespace tactex::evaluation {

struct TruthComparisonOptions {
  double beyond_distance = 0.003;  // m: a point farther from the truth counts as beyond
  // ICP passes of the alignment, each with this maximum correspondence distance (m): a wide
  // pass pulls a smeared cloud in, the tight ones fit it to the points that agree with the
  // truth rather than to its outliers.
  std::vector<double> alignment_distances = {0.01, 0.004, 0.002};
  int alignment_iterations = 50;  // per pass
  // A full-turn closure is false when the true rotation between its two keyframes is farther
  // than this from a full turn (rad): either the object's true turn about the roll axis
  // between them is not 2 pi within it (an object that stalled while the rollers turned shows
  // the same contacts again after no turn at all, and a rotation of 0 and one of 2 pi look the
  // same in the hand), or the remaining rotation between the two poses in the hand exceeds it. 0.12
  // rad moves a point 25 mm from the rotation centre (half the widest extent the object set allows,
  // 50 mm) by 3 mm, the distance the cloud statistics count as beyond: a closure off by more
  // misplaces the far side of the object by more than the error the evaluation tolerates. A true
  // full turn matched to the nearest keyframe (keyframes every 0.05 rad of odometry) and refined by
  // ICP (corrections up to 0.08 rad) stays well inside it.
  double full_turn_tolerance = 0.12;
  // A footprint revisit measures where the later keyframe's patches lie relative to the
  // earlier keyframe (LoopClosureRecord::earlier_from_later). It is false when that measurement,
  // applied to the later keyframe's true contacts with the earlier keyframe's true pose, puts
  // them farther from the true surface (the roll's true contacts) than this, by the median
  // over the patch (m). Sliding along a surface that does not pin the slide down (a cylinder
  // about its axis) moves no point off it: the registration keeps its seed there and the graph
  // gives it no weight, so it is not counted against the closure. The bound is the median a
  // whole reconstruction may have and still hold (hold_median): a closure that misplaces its
  // patch by more cannot be part of a reconstruction that holds.
  double revisit_max_distance = 0.0015;
  // A case holds when the median distance is at most hold_median and the share beyond
  // beyond_distance at most hold_beyond_share (the bar).
  double hold_median = 0.0015;  // m
  double hold_beyond_share = 0.10;

  // Throws std::invalid_argument naming the field for a non-positive distance, tolerance or
  // iteration count, no alignment pass, or a share outside [0, 1].
  void validate() const;
};

struct CloudComparison {
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  Eigen::Index points = 0;  // reconstructed points compared
  double median = kNone;    // m, NaN without points
  double p90 = kNone;       // m, 90th percentile (linear between order statistics)
  double beyond_share = kNone;
  // The other way round: the share of the true contacts within beyond_distance of an aligned
  // reconstructed point. A cloud of a few patches can lie right on the truth and still miss
  // most of the section.
  double coverage = kNone;
  // The best rigid alignment found: truth frame <- reconstruction frame.
  Eigen::Isometry3d truth_from_reconstruction = Eigen::Isometry3d::Identity();
  Eigen::VectorXd distances;  // m, per reconstructed point, after the alignment
};

// Aligns `reconstructed` onto `truth` by ICP from each seed (truth <- reconstruction), pass
// after pass, and keeps the alignment (any seed itself, or after any of its passes) whose
// median distance is smallest: the best rigid alignment by the statistic reported. Then the
// statistics of the per-point distances to the nearest truth point. An empty reconstruction gives 0
// points and NaN statistics. Throws std::invalid_argument for an empty truth, no seed, or bad
// options.
[[nodiscard]] CloudComparison compareCloud(const Eigen::Matrix3Xd& reconstructed,
                                           const Eigen::Matrix3Xd& truth,
                                           const std::vector<Eigen::Isometry3d>& seeds,
                                           const TruthComparisonOptions& options = {});

// How far (rad) the estimated orientation turned away from the true one between two instants:
// the estimate's relation to the truth (true object <- estimated object, both from their
// poses in the hand) at the start against that at the end. Independent of the frame the
// reconstruction chose and of how well its cloud aligns: 0 whenever the estimate follows
// every true turn.
[[nodiscard]] double orientationDrift(const Eigen::Isometry3d& estimated_start,
                                      const Eigen::Isometry3d& true_start,
                                      const Eigen::Isometry3d& estimated_end,
                                      const Eigen::Isometry3d& true_end);

// Whether the comparison meets the options' bar (false without points).
[[nodiscard]] bool holds(const CloudComparison& comparison, const TruthComparisonOptions& options);

// One loop-closure record of the reconstruction against the truth.
struct ClosureCheck {
  int earlier = 0;  // keyframe indices
  int later = 0;
  bool full_turn = false;
  bool in_graph = false;   // what the pose graph took: ICP accepted it, or a full turn
  double true_turn = 0.0;  // rad the object truly turned about the roll axis between the two
  // Full turns: how wrong the closure's claim is (rad): the larger of |true_turn - 2 pi| and
  // the angle between the rotation it measured (earlier_from_later) and the true one, less
  // its twist about the grasp axis (hand x), which leaves the contacts in place; 0 for an
  // exact full turn measured exactly. NaN for revisits.
  double full_turn_error = CloudComparison::kNone;
  double grasp_axis_twist = CloudComparison::kNone;  // rad, that twist; NaN for revisits
  // Full turns: the angle between the two true poses in the hand (rad), what a closure that
  // measured "back where it was" gets wrong. NaN for revisits.
  double pose_change = CloudComparison::kNone;
  bool registered = false;  // ICP accepted the closure (a full turn may stand without it)
  // Revisits: the median distance (m) from the true surface at which the closure's
  // measurement puts the later keyframe's true contacts. NaN for full turns.
  double revisit_distance = CloudComparison::kNone;
  bool is_false = false;  // only closures in the graph can be false
};

// Checks every closure record against the truth of the roll the frames came from. `frames`
// are the reconstruction's frame records, one per rolled frame in order (their keyframe
// indices say which frame each keyframe was). Throws
// std::invalid_argument when the records do not match the truth's frames or name a keyframe
// that no frame record holds.
[[nodiscard]] std::vector<ClosureCheck> checkClosures(
    const std::vector<estimation::LoopClosureRecord>& loops,
    const std::vector<estimation::FrameRecord>& frames, const SectionRollTruth& truth,
    const TruthComparisonOptions& options = {});

// One keyframe's estimated pose against the truth, in the frame of the cloud's best alignment:
// where the reconstruction puts the surface this keyframe touched. Which keyframes carry a
// cloud's points beyond the bar says whether a pose went wrong where a closure joined, drifted
// between closures, or was never wrong (then the sensing is what the points miss by).
struct KeyframeCheck {
  int keyframe = 0;
  double time = 0.0;            // s
  double true_turn = 0.0;       // rad the object truly turned about the roll axis since keyframe 0
  double rotation_error = 0.0;  // rad between the aligned estimate of the pose and the true one
  // m, median over the keyframe's true contacts of the distance from where they truly lie to
  // where the aligned estimate puts them (NaN when its frame touched nothing).
  double placement_error = CloudComparison::kNone;
  // m, in the hand frame: where the aligned estimate puts the object's true centroid less
  // where it truly is. Its component along the grasp axis (hand x) is the centring between the
  // fingers, the others the rotation centre's.
  Eigen::Vector3d centre_error = Eigen::Vector3d::Zero();
};

// Every keyframe's pose (keyframe_poses[k], hand <- object) against the truth of the roll,
// the estimate taken into the truth's frame by `truth_from_reconstruction` (a CloudComparison's
// alignment). `frames` are the reconstruction's frame records, one per rolled frame. Throws
// std::invalid_argument as checkClosures does.
[[nodiscard]] std::vector<KeyframeCheck> checkKeyframes(
    const std::vector<Eigen::Isometry3d>& keyframe_poses,
    const std::vector<estimation::FrameRecord>& frames, const SectionRollTruth& truth,
    const Eigen::Isometry3d& truth_from_reconstruction);

// The settings every case of a run shares.
struct ReconstructionSettings {
  RollWorldSettings world;      // its config.seed seeds the world's noise
  double seconds = 4.0;         // simulated roll
  double roll_rate = 3.14;      // rad/s
  double grip_squeeze = 0.005;  // m, SectionRollSpec::grip_squeeze
  estimation::ReconstructorOptions reconstructor;
  TruthComparisonOptions comparison;
};

struct ReconstructionEvaluation {
  int grasp = 0;
  double grasp_polar = 0.0;    // rad, the grid's polar angle of the section axis
  double grasp_azimuth = 0.0;  // rad, its azimuth
  int frames = 0;
  int keyframes = 0;
  // rad the object truly turned about the roll axis over the roll: below 2 pi the section was
  // not explored all the way round, whatever the cloud's distances say.
  double true_turn = 0.0;
  CloudComparison cloud;
  double drift = CloudComparison::kNone;  // rad, orientationDrift, first to last keyframe
  std::vector<ClosureCheck> closures;
  std::vector<KeyframeCheck> keyframe_checks;  // one per keyframe, in order
  int closures_in_graph = 0;
  int false_closures = 0;
  bool holds = false;
  Eigen::Matrix3Xd cloud_in_truth;  // the reconstructed cloud after the alignment (m)
  double roll_seconds = 0.0;        // wall time of the simulation
  double reconstruction_seconds = 0.0;
  double comparison_seconds = 0.0;
  // Set instead of the numbers when the roll or the reconstruction threw (a frame the estimator
  // refuses, such as an object gone from between the rollers): the pair fails, and an
  // evaluation over many pairs records it and goes on.
  std::string error;
};

// Rolls `task`'s object from initial grasp `grasp` (0..71, grasp_grid.hpp), reconstructs, then
// compares with the truth. Throws std::invalid_argument for a grasp out of range or settings out
// of range (naming the field), and what the world's constructor throws.
[[nodiscard]] ReconstructionEvaluation evaluateReconstruction(
    const sim::InsertionTask& task, int grasp, const ReconstructionSettings& settings);

}  // namespace tactex::evaluation
