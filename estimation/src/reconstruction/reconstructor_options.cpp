#include "tactex/estimation/reconstruction/reconstructor_options.hpp"

#include <string>

namespace tactex::estimation {
namespace {

using robot::ValueRange;
using List = robot::ParameterList<ReconstructorOptions>;

// Accessors of a field inside a nested options struct of ReconstructorOptions.
template <typename Group, typename T>
List::Accessor<T> nested(Group ReconstructorOptions::*group, T Group::*field) {
  return [group, field](ReconstructorOptions& options) -> T& { return (options.*group).*field; };
}

// The scalar fields of one of the three registrations, named `prefix`_field.
void addRegistration(List& list, const std::string& prefix,
                     RegistrationOptions ReconstructorOptions::*group, const std::string& use) {
  using R = RegistrationOptions;
  const std::string p = prefix + "_";
  const std::string u = use + ": ";
  list.real(p + "capture_distance", nested(group, &R::capture_distance), "m",
            ValueRange::positive(), u + "correspondence distance of the first ICP pass")
      .real(p + "max_correspondence_distance", nested(group, &R::max_correspondence_distance), "m",
            ValueRange::positive(), u + "correspondence distance of the final pass and statistics")
      .integer(p + "max_iterations", nested(group, &R::max_iterations), "", ValueRange::atLeast(1),
               u + "ICP iterations per pass")
      .integer(p + "source_stride", nested(group, &R::source_stride), "", ValueRange::atLeast(1),
               u + "every n-th source point enters ICP")
      .integer(p + "min_points", nested(group, &R::min_points), "", ValueRange::atLeast(1),
               u + "fewest points per cloud, after striding")
      .real(p + "search_epsilon", nested(group, &R::search_epsilon), "", ValueRange::nonNegative(),
            u + "approximate neighbours: a match within (1 + eps) of the nearest distance")
      .real(p + "max_rms_residual", nested(group, &R::max_rms_residual), "m",
            ValueRange::positive(), u + "largest point-to-plane RMS residual accepted")
      .real(p + "min_inlier_fraction", nested(group, &R::min_inlier_fraction), "",
            ValueRange::closed(0.0, 1.0), u + "smallest share of source points with a match")
      .real(p + "degeneracy_ratio", nested(group, &R::degeneracy_ratio), "",
            ValueRange::leftOpen(0.0, 1.0),
            u + "a direction whose curvature is below this share of the largest is unconstrained")
      .real(p + "max_correction_angle", nested(group, &R::max_correction_angle), "rad",
            ValueRange::positive(), u + "largest rotation away from the seed accepted")
      .real(p + "max_correction_translation", nested(group, &R::max_correction_translation), "m",
            ValueRange::positive(), u + "largest translation away from the seed accepted")
      .real(p + "residual_sigma", nested(group, &R::residual_sigma), "m", ValueRange::positive(),
            u + "per-point residual that scales the registration's information");
}

void addLoopSearch(List& list) {
  using L = LoopClosureOptions;
  constexpr auto group = &ReconstructorOptions::loop_search;
  list.real("loop_search_min_turn", nested(group, &L::min_turn), "rad", ValueRange::positive(),
            "footprint revisits: least odometric turn between the two keyframes")
      .real("loop_search_max_centre_distance", nested(group, &L::max_centre_distance), "m",
            ValueRange::positive(), "footprint revisits: largest distance of the patch centres")
      .real("loop_search_min_normal_cosine", nested(group, &L::min_normal_cosine), "",
            ValueRange::closed(-1.0, 1.0),
            "footprint revisits: least cosine between the patch normals")
      .integer("loop_search_stride", nested(group, &L::stride), "", ValueRange::atLeast(1),
               "footprint revisits: every n-th eligible later keyframe is considered");
}

void addRevolutionSearch(List& list) {
  using V = RevolutionClosureOptions;
  constexpr auto group = &ReconstructorOptions::revolution_search;
  list.real("revolution_search_min_transmission", nested(group, &V::min_transmission), "",
            ValueRange::leftOpen(0.0, 1.0),
            "full turns: least share of the odometric turn that reaches the object")
      .real("revolution_search_max_distance", nested(group, &V::max_distance), "m",
            ValueRange::positive(), "full turns: largest RMS displacement of the contacts")
      .real("revolution_search_exclusion", nested(group, &V::exclusion), "rad",
            ValueRange::nonNegative(),
            "full turns: matches closer than this to the best one are not compared with it")
      .real("revolution_search_min_contrast", nested(group, &V::min_contrast), "",
            ValueRange::atLeast(1.0),
            "full turns: every other match must be this many times farther than the best")
      .real("revolution_search_max_pitch_change", nested(group, &V::max_pitch_change), "rad",
            ValueRange::nonNegative(), "full turns: largest change of a pitch joint")
      .real("revolution_search_max_span_deviation", nested(group, &V::max_span_deviation), "",
            ValueRange::nonNegative(),
            "full turns: largest share by which a match's odometric span may differ from the "
            "median of its revolution's (0: any)")
      .integer("revolution_search_min_matches_unconfirmed",
               nested(group, &V::min_matches_unconfirmed), "", ValueRange::nonNegative(),
               "full turns: a revolution with fewer matches keeps only those ICP confirms")
      .integer("revolution_search_stride", nested(group, &V::stride), "", ValueRange::atLeast(1),
               "full turns: every n-th eligible later keyframe is considered");
}

void addRotationCentre(List& list) {
  using C = RotationCentreOptions;
  constexpr auto group = &ReconstructorOptions::rotation_centre;
  list.real("rotation_centre_half_range", nested(group, &C::half_range), "m",
            ValueRange::positive(), "rotation centre: distance searched on each side of the guess")
      .real("rotation_centre_step", nested(group, &C::step), "m", ValueRange::positive(),
            "rotation centre: spacing of the candidates")
      .real("rotation_centre_voxel_leaf", nested(group, &C::voxel_leaf), "m",
            ValueRange::positive(), "rotation centre: voxel size of the compactness count")
      .real("rotation_centre_refine_leaf", nested(group, &C::refine_leaf), "m",
            ValueRange::positive(), "rotation centre: voxel size of the refining count")
      .real("rotation_centre_refine_half_range", nested(group, &C::refine_half_range), "m",
            ValueRange::nonNegative(),
            "rotation centre: distance refined on each side of the coarse centre (0: none)")
      .real("rotation_centre_shifted_half_range", nested(group, &C::shifted_half_range), "m",
            ValueRange::nonNegative(),
            "rotation centre: distance searched along hand x and z once the centring's shifts "
            "are known");
}

List buildParameters() {
  using O = ReconstructorOptions;
  List list("ReconstructorOptions");
  list.integer("min_contact_pixels", &O::min_contact_pixels, "", ValueRange::atLeast(1),
               "pixels in contact from which a roller counts as touching")
      .real("keyframe_angle", &O::keyframe_angle, "rad", ValueRange::positive(),
            "odometric rotation between keyframes")
      .real("keyframe_translation", &O::keyframe_translation, "m", ValueRange::positive(),
            "motion of the contact midpoint between keyframes")
      .boolean("pitch_drags_object", &O::pitch_drags_object,
               "pitching the rollers turns the object (free in the grasp)")
      .boolean("detect_still_object", &O::detect_still_object,
               "notice an object that does not turn although the rollers do")
      .real("still_contact_distance", &O::still_contact_distance, "m", ValueRange::positive(),
            "still object: largest motion of a contact across the grasp axis")
      .real("still_grasp_axis_distance", &O::still_grasp_axis_distance, "m", ValueRange::positive(),
            "still object: largest motion of a contact along the grasp axis")
      .real("still_pixel_change", &O::still_pixel_change, "", ValueRange::nonNegative(),
            "still object: largest change of a patch's pixel count, as a share")
      .real("still_visible_change", &O::still_visible_change, "m", ValueRange::positive(),
            "still object: surface motion the tracked turn must predict before it is disbelieved")
      .real("still_max_turn", &O::still_max_turn, "rad", ValueRange::positive(),
            "still object: turn after which an unchanged reference counts as round, not still")
      .real("odometry_relative_sigma", &O::odometry_relative_sigma, "", ValueRange::nonNegative(),
            "odometry uncertainty as a share of the keyframe-to-keyframe rotation")
      .real("odometry_rotation_sigma", &O::odometry_rotation_sigma, "rad", ValueRange::positive(),
            "odometry rotation uncertainty: floor and off-axis components")
      .real("odometry_translation_sigma", &O::odometry_translation_sigma, "m",
            ValueRange::positive(), "odometry translation uncertainty")
      .boolean("sequential_icp", &O::sequential_icp, "ICP between neighbouring keyframes");
  addRegistration(list, "sequential", &O::sequential, "sequential ICP");
  addRegistration(list, "loop", &O::loop, "full-turn ICP");
  addRegistration(list, "revisit", &O::revisit, "footprint-revisit ICP");
  addLoopSearch(list);
  addRevolutionSearch(list);
  list.integer("signature_min_pixels", &O::signature_min_pixels, "", ValueRange::atLeast(1),
               "pixels from which a side's contact enters the contact signature")
      .real("revolution_rotation_sigma", &O::revolution_rotation_sigma, "rad",
            ValueRange::positive(), "full-turn hypothesis: rotation uncertainty")
      .real("revolution_translation_sigma", &O::revolution_translation_sigma, "m",
            ValueRange::positive(), "full-turn hypothesis: translation uncertainty")
      .integer("loop_submap_half_width", &O::loop_submap_half_width, "", ValueRange::nonNegative(),
               "keyframes on each side of the earlier one merged into a closure's target")
      .integer("loop_passes", &O::loop_passes, "", ValueRange::atLeast(1),
               "closure passes per revolution (the first closes the full turns)")
      .integer("moving_revolutions", &O::moving_revolutions, "", ValueRange::nonNegative(),
               "revolutions that move when one closes, the newest (0: all)")
      .boolean("fixed_rotation_centre", &O::fixed_rotation_centre,
               "the object turns about a point fixed in the hand");
  addRotationCentre(list);
  list.integer("contact_centring_iterations", &O::contact_centring_iterations, "",
               ValueRange::nonNegative(),
               "rounds of centring the cloud between each keyframe's contacts (0: off)")
      .integer("shifted_centre_rounds", &O::shifted_centre_rounds, "", ValueRange::nonNegative(),
               "rounds of searching the rotation centre again with the centring's shifts held "
               "(0: off)")
      .real("voxel_leaf", &O::voxel_leaf, "m", ValueRange::positive(),
            "voxel size of the merged cloud");
  return list;
}

}  // namespace

const robot::ParameterList<ReconstructorOptions>& ReconstructorOptions::parameters() {
  static const List list = buildParameters();
  return list;
}

}  // namespace tactex::estimation
