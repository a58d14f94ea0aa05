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
};

// For every `stride`-th keyframe that has turned at least min_turn past some earlier one, the
// earlier keyframe whose patches (either roller) come closest to its own, if within range.
[[nodiscard]] std::vector<LoopCandidate> findLoopCandidates(
    const std::vector<KeyframeFootprint>& footprints, const LoopClosureOptions& options);

}  // namespace tactex::estimation
