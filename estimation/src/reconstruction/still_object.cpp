#include "still_object.hpp"

#include <algorithm>
#include <cmath>

namespace tactex::estimation::detail {

double surfaceSweepRate(const std::array<TactilePatch, 2>& patches,
                        const std::array<bool, 2>& touching, const Eigen::Vector3d& axis,
                        const Eigen::Vector3d& centre) {
  double fastest = 0.0;
  for (int s = 0; s < 2; ++s) {
    const TactilePatch& patch = patches[s];
    if (!touching[s] || patch.count == 0) continue;
    // n . (axis x (p - c)) = (p - c) . (n x axis), summed over the points.
    double sum = 0.0;
    for (int i = 0; i < patch.count; ++i) {
      const Eigen::Vector3d lever = patch.points.col(i) - centre;
      sum += lever.dot(patch.normals.col(i).cross(axis));
    }
    fastest = std::max(fastest, std::abs(sum / patch.count));
  }
  return fastest;
}

bool patchesUnchanged(const std::array<TactilePatch, 2>& patches,
                      const std::array<bool, 2>& touching, const Keyframe& reference, double along,
                      const ReconstructorOptions& options) {
  bool any = false;
  for (int s = 0; s < 2; ++s) {
    if (touching[s] != reference.touching[s]) return false;
    if (!touching[s]) continue;
    const Eigen::Vector3d moved = patches[s].contactPoint() - reference.patches[s].contactPoint();
    if (std::abs(moved.x()) > along) return false;
    if (moved.tail<2>().norm() > options.still_contact_distance) return false;
    const int count = reference.patches[s].count;
    const double pixels = std::max(2.0, options.still_pixel_change * count);
    if (std::abs(patches[s].count - count) > pixels) return false;
    any = true;
  }
  return any;
}

void dropKeyframesAfter(int reference, const ReconstructorOptions& options,
                        ReconstructorState& state) {
  const auto keep = static_cast<std::size_t>(reference + 1);
  if (state.keyframes.size() <= keep) return;
  state.keyframes.resize(keep);
  state.signatures.resize(keep);
  while (!state.chain_edges.empty() && state.chain_edges.back().to > reference) {
    state.chain_edges.pop_back();
    state.chain_from_odometry.pop_back();
  }
  for (auto record = state.records.rbegin(); record != state.records.rend(); ++record) {
    if (record->keyframe >= 0 && record->keyframe <= reference) break;
    if (record->keyframe > reference) {
      record->keyframe = -1;
      record->use = FrameUse::kStill;
    }
  }
  if (state.full_turn_keyframe > reference) {
    state.full_turn_detected = false;
    state.full_turn_keyframe = -1;
  }
  if (options.sequential_icp) {
    const Keyframe& kept = state.keyframes.back();
    Eigen::Matrix3Xd points(3, 0), normals(3, 0);
    stackPatches(kept.patches, kept.touching, Eigen::Isometry3d::Identity(), points, normals);
    state.sequential.setTarget(points, normals);
  }
}

}  // namespace tactex::estimation::detail
