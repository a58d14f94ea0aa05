// Loop-closure candidates: pairs of keyframes far apart in accumulated rotation (the object
// has turned about 180 degrees, so the other roller is back over the same surface, or 360,
// so the same roller is) whose contact patches land on the same spot of the object.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace tactex::estimation {

// Where a keyframe's two patches lie on the object, under the current pose estimate.
struct KeyframeFootprint {
  double turned = 0.0;  // rad the object has turned since the first keyframe
  std::array<bool, 2> touching{false, false};
  std::array<Eigen::Vector3d, 2> centre;  // contact point in the object frame, m
  std::array<Eigen::Vector3d, 2> normal;  // unit mean surface normal in the object frame
};

struct LoopClosureOptions {
  double min_turn = 2.6;               // rad (~150 deg) between the two keyframes
  double max_centre_distance = 0.005;  // m between matching patch centres
  double min_normal_cosine = 0.7;      // between matching patch normals
  int stride = 3;                      // consider every n-th eligible later keyframe
};

struct LoopCandidate {
  int earlier = 0;
  int later = 0;
  double distance = 0.0;  // m, closest matching pair of patch centres
  // Full turns: whether the match could be checked against the others of its revolution (there
  // were min_matches_unconfirmed of them); one that could not stands only when ICP confirms it.
  bool cross_checked = true;
};

// For every `stride`-th keyframe from `first_later` on that has turned at least min_turn past
// some earlier one (any keyframe before it, also before `first_later`), the earlier keyframe
// whose patches (either roller) come closest to its own, if within range.
[[nodiscard]] std::vector<LoopCandidate> findLoopCandidates(
    const std::vector<KeyframeFootprint>& footprints, const LoopClosureOptions& options,
    int first_later = 0);

// Where a keyframe's contacts lie in the hand frame. The object's centroid stays centred in the
// grasp, so after one full turn about the roll axis the object is back in the same pose in the
// hand and the contacts repeat, whatever the pose estimate has drifted to: the signature finds
// the revolution closure without trusting the drifting chain (footprints need the chain to be
// within a few millimetres).
struct ContactSignature {
  double turned = 0.0;  // rad, odometric, since the first keyframe
  std::array<bool, 2> touching{false, false};
  std::array<Eigen::Vector3d, 2> contact;  // hand frame, m
  // Pitch joints: a full turn brings the object back only about an unchanged roll axis, so
  // keyframes taken while the rollers pitched (the section change) match nothing.
  std::array<double, 2> pitch{0.0, 0.0};
};

struct RevolutionClosureOptions {
  // Slip only loses turn: the object turns between this share and all of the odometric angle,
  // so a full turn lies between 2 pi and 2 pi / min_transmission of odometric rotation.
  double min_transmission = 0.7;
  double max_distance = 6e-4;  // m, RMS over the touching sides of the contact displacement
  // The best match must stand out: every match more than `exclusion` rad (odometric) from it is
  // at least `min_contrast` times as far, else the contacts do not pin the turn down (a shape
  // nearly round about the roll axis).
  double exclusion = 0.15;
  double min_contrast = 2.0;
  // rad per pitch joint between the two keyframes: a section change pitches by tenths of a
  // radian, while two readings of an unchanged pitch through encoders with 0.5 degree noise
  // differ by up to 0.037 rad (3 sigma). A narrower window drops most keyframes at random, the
  // one truly a turn before among them, and the best remaining match lies degrees off.
  double max_pitch_change = 0.04;
  // Every full turn of one revolution spans about the same odometric angle (the slip varies
  // along a turn, but a whole turn averages it): a match whose span differs from the median of
  // its revolution's by more than this share paired keyframes that are not one turn apart (a
  // contact pattern that nearly repeats a few degrees away). 0 keeps every match.
  double max_span_deviation = 0.015;
  // A revolution with fewer matches than this cannot check their spans against each other (and
  // in the Simbody world the object can shift in the grasp over a turn, so "back where it was"
  // may be wrong): its matches are marked unchecked (LoopCandidate::cross_checked).
  int min_matches_unconfirmed = 3;
  int stride = 1;  // consider every n-th eligible later keyframe
};

// The earlier keyframe (at or after `first`) one full turn before `later` whose contact signature
// matches `later`'s, when the match is close and unique; false otherwise.
[[nodiscard]] bool matchFullTurn(const std::vector<ContactSignature>& signatures, int first,
                                 int later, const RevolutionClosureOptions& options,
                                 LoopCandidate& match);

// For every `stride`-th keyframe from `first` on that has turned a full revolution past
// some keyframe at or after `first` (one revolution of one section: same roll axis in the object),
// the earlier keyframe whose contact signature matches it, when the match is close and unique
// and its odometric span agrees with the other matches' (max_span_deviation; needs three).
[[nodiscard]] std::vector<LoopCandidate> findRevolutionCandidates(
    const std::vector<ContactSignature>& signatures, int first,
    const RevolutionClosureOptions& options);

}  // namespace tactex::estimation
