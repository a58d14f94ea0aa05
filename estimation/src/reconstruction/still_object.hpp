// A grasped object that does not turn although the rollers do: dropped from the grasp but still
// touching, jammed, or slipping completely. The rolling odometry cannot tell (it integrates the
// rollers), and the full-turn closures cannot either (the frozen contacts match at every
// separation, and a full turn is the same rotation as none). The tactile patches can: on a
// turning object the contacts move over the rollers unless the surface under them is round
// about the rotation axis, and how round it is there is seen in the patch's own normals.
//
// The test, per frame: the contacts have not moved in the hand since a reference keyframe, and
// the rotation tracked since then would have moved the reference's surface visibly (by more
// than ReconstructorOptions::still_visible_change along its normals). Then the object has stood
// still since the reference: the tracker returns to the reference's pose and the keyframes made
// since (duplicates of the reference at poses that turned) are dropped. On a surface round about
// the axis nothing would have changed visibly, so the odometry is kept there: unobservable.
#pragma once

#include <Eigen/Core>
#include <array>

#include "reconstructor_state.hpp"
#include "tactex/estimation/reconstruction/reconstructor_options.hpp"
#include "tactex/estimation/reconstruction/tactile_patch.hpp"

namespace tactex::estimation::detail {

// How fast the touching patches' surface moves along its own normals per radian the object
// turns about `axis` (unit, hand frame) through `centre`: per side, the mean over its points of
// n . (axis x (p - centre)), in m/rad; the largest magnitude over the sides. Zero on a surface
// of revolution about that axis (it slides along itself); the normal noise averages out.
[[nodiscard]] double surfaceSweepRate(const std::array<TactilePatch, 2>& patches,
                                      const std::array<bool, 2>& touching,
                                      const Eigen::Vector3d& axis, const Eigen::Vector3d& centre);

// Whether the same sides touch as at `reference` and each touching side's patch repeats the
// reference's: its contact within still_contact_distance across the grasp axis (hand y, z) and
// within `along` along it (where the finger encoders' noise moves the patches), its pixel count
// within still_pixel_change (a share, at least two pixels) of the reference's.
[[nodiscard]] bool patchesUnchanged(const std::array<TactilePatch, 2>& patches,
                                    const std::array<bool, 2>& touching, const Keyframe& reference,
                                    double along, const ReconstructorOptions& options);

// Removes the keyframes after `reference` with their signatures and chain edges; their frame
// records no longer name a keyframe (use kStill). Clears the full-turn flag when the keyframe
// that set it is gone. The sequential registration target is rebuilt from the reference when
// sequential ICP is on.
void dropKeyframesAfter(int reference, const ReconstructorOptions& options,
                        ReconstructorState& state);

}  // namespace tactex::estimation::detail
