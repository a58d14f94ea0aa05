// Options of the tactile reconstruction (TactileReconstructor): keyframing, the odometry and
// closure uncertainties, the three registrations (sequential, full turn, footprint revisit),
// the closure searches and the rotation-centre model. They describe themselves
// (robot::ParameterList): ReconstructorOptions::parameters() names, bounds and explains each.
#pragma once

#include "tactex/estimation/reconstruction/loop_closure.hpp"
#include "tactex/estimation/reconstruction/patch_registration.hpp"
#include "tactex/estimation/reconstruction/rotation_centre.hpp"
#include "tactex/robot/parameter_list.hpp"

namespace tactex::estimation {

struct ReconstructorOptions {
  // Fewer on a roller: that roller is not touching. A contact of a handful of pixels (a corner
  // or an edge brushing the gel, a contact leaving the map) still locates itself to a fraction
  // of a millimetre by its depth-weighted centre, and without it the odometry has to guess
  // that contact (it mirrors the other one onto the grasp axis); with 20 the kinematic world's
  // lumpy objects had a roller "not touching" in half their frames and the odometry ran up to twice
  // the true rate there.
  int min_contact_pixels = 5;
  double keyframe_angle = 0.05;         // rad of odometric rotation between keyframes (~3 deg)
  double keyframe_translation = 0.002;  // m
  // Whether pitching the rollers turns the object (free in the grasp) or not (pressed on a
  // support surface). The caller knows which phase it is in; see setPitchDragsObject().
  bool pitch_drags_object = true;

  // A still object (still_object.hpp): the rollers turn, the object does not (dropped, jammed,
  // slipping completely). Detected when every touching patch has stayed within these
  // distances (and pixel counts) of a keyframe's while the rotation tracked since would have
  // moved that keyframe's surface along its normals by more than still_visible_change. The
  // prediction is to first order in the angle, so a reference is given up after still_max_turn: its
  // surface is round enough about the axis that turning and standing still look alike.
  bool detect_still_object = true;
  double still_contact_distance = 2.5e-4;   // m, across the grasp axis (hand y, z)
  double still_grasp_axis_distance = 5e-4;  // m, along it (finger encoder noise moves it)
  double still_pixel_change = 0.2;          // share of the pixels in contact
  double still_visible_change = 5e-4;       // m
  double still_max_turn = 0.35;             // rad (20 deg)

  // Odometry edge uncertainty: slip makes the turned angle uncertain in proportion to it.
  double odometry_relative_sigma = 0.2;      // share of the keyframe-to-keyframe rotation
  double odometry_rotation_sigma = 0.003;    // rad, floor and off-axis components
  double odometry_translation_sigma = 5e-4;  // m

  // ICP between neighbouring keyframes, seeded by odometry. Off by default: on small contacts
  // (a few tens of pixels at 0.8 mm gel indentation, as in the kinematic world) it measures the
  // slide along the track with a bias that the chain accumulates while its information claims
  // a fraction of a degree per keyframe, and the pose graph then trusts the biased chain
  // against the loop closures (README: reconstruction). The full-turn closures (contact
  // signatures) are what removes the slip drift. Large patches (hundreds of pixels) register
  // well; turn it on for such sensors.
  bool sequential_icp = false;
  // Neighbouring keyframes: odometry is off by the slip share of a few degrees at most, so a
  // larger correction is a false minimum.
  RegistrationOptions sequential = [] {
    RegistrationOptions options;
    options.max_correction_angle = 0.06;
    options.max_correction_translation = 0.001;
    return options;
  }();
  // Full-turn closures start from their hypothesis (the same pose in the hand), right to about
  // the keyframe spacing (keyframe_angle): a larger correction is a false minimum of the small
  // patches.
  RegistrationOptions loop = [] {
    RegistrationOptions options;
    options.capture_distance = 0.003;
    options.max_iterations = 40;
    options.max_correction_angle = 0.08;
    options.max_correction_translation = 0.002;
    return options;
  }();
  // Footprint revisits are registered after the full turns have been closed, when the poses are
  // within a few degrees: a larger correction is a false minimum of the small patches.
  RegistrationOptions revisit = [] {
    RegistrationOptions options;
    options.capture_distance = 0.003;
    options.max_iterations = 40;
    options.max_correction_angle = 0.1;
    options.max_correction_translation = 0.003;
    return options;
  }();
  LoopClosureOptions loop_search;
  // Full-turn closures found from the contacts in the hand (see ContactSignature). ICP pins
  // down what the patches' shape constrains; along the directions it cannot see (sliding along
  // the track) the closure keeps its hypothesis "same pose in the hand as one turn before",
  // as uncertain as the keyframe spacing the match resolves.
  RevolutionClosureOptions revolution_search;
  int signature_min_pixels = 5;  // a side's contact enters the signature from this many pixels
  double revolution_rotation_sigma = 0.03;      // rad, about the contact midpoint
  double revolution_translation_sigma = 0.001;  // m
  int loop_submap_half_width = 2;  // earlier keyframes on each side merged into the target
  // Pass 0 closes the full turns; later passes add footprint revisits and re-register all loops
  // from the optimized poses (better seeds).
  int loop_passes = 3;
  // How many revolutions move when one closes: the new one and the moving_revolutions - 1 closed
  // before it. The older ones stay where their last closing put them (fixed anchors of the pose
  // graph, a fixed part of the cloud the rotation centre and the centring are judged against),
  // and only closures with a moving later keyframe are registered, so a closing costs what these
  // revolutions cost. 0: every closing re-registers and re-optimizes every keyframe since
  // tracking started, at a cost that grows with the sections scanned.
  int moving_revolutions = 0;
  // The fingers keep the object centred, so it turns about a point fixed in the hand; after each
  // optimization the poses keep their rotations and take their translations from that point,
  // whose height is found by cloud compactness (rotation_centre.hpp). The odometry's own
  // centre, the contact midpoint, wanders with the shape.
  bool fixed_rotation_centre = true;
  RotationCentreOptions rotation_centre;
  // After the last pass, each pose also moves along the grasp axis until the cloud's extent is
  // centred on its keyframe's contacts (centredBetweenContacts, this many rounds; 0: off), and
  // the chain's odometry edges take their translations from the centred poses.
  int contact_centring_iterations = 3;
  // Then, this many times, the rotation centre is searched again along hand x and z with the
  // centring's shifts held (estimateShiftedRotationCentre) and the poses are turned about it and
  // centred anew (0: off; only once a full turn closed and while no revolution is settled,
  // moving_revolutions = 0). With 2, on the kinematic world's 15 canonical objects x 12 grasps
  // 167 instead of 161 pairs hold.
  int shifted_centre_rounds = 2;
  double voxel_leaf = 0.001;  // m, merged cloud

  // Every field above (the nested registration, loop-search, revolution-search and
  // rotation-centre options with their group's prefix: loop_capture_distance,
  // revolution_search_max_distance, rotation_centre_step, ...), with unit, range and
  // description. TactileReconstructor validates its options through it.
  static const robot::ParameterList<ReconstructorOptions>& parameters();
};

}  // namespace tactex::estimation
