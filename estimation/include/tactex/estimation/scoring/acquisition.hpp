// Which section to explore next (paper eq. 5 and 6, and the baselines it is compared with):
// the policy AcquisitionSettings names (acquisition_policy.hpp) picks an orientation from its
// fit scores, then a section from that orientation's section scores.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <random>
#include <string>
#include <vector>

#include "tactex/estimation/belief/surface_samples.hpp"
#include "tactex/estimation/scoring/acquisition_policy.hpp"
#include "tactex/estimation/scoring/acquisition_settings.hpp"
#include "tactex/estimation/scoring/fit_scorer.hpp"
#include "tactex/estimation/scoring/fit_scorer_model.hpp"
#include "tactex/estimation/scoring/orientation_grid.hpp"

namespace tactex::estimation {

// What the acquisition chose and why: a plain value (no references into the scorer), so a
// behaviour-tree node can put it on the blackboard.
struct SectionChoice {
  std::string policy = "ucb";  // the registered name of the policy that chose (aliases resolved)
  double lambda = 0.0;
  int orientation_index = -1;
  int tilt_index = -1;
  int axial_index = -1;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // world <- object
  OrientationAngles angles;
  int section_index = -1;
  double section_height = 0.0;  // world z of the section's centre, object centre at 0 (m)
  double section_width = 0.0;   // m
  // The scores behind the choice (m); acquisition values as the policy ranked them.
  double orientation_mean = 0.0;
  double orientation_stddev = 0.0;
  double orientation_fit_probability = 0.0;
  double orientation_acquisition = 0.0;
  double section_mean = 0.0;
  double section_stddev = 0.0;
  double section_acquisition = 0.0;
};

// Index choices on score statistics alone. Throw std::invalid_argument for empty scores,
// statistics of mismatched sizes or a lambda that is not finite and >= 0 (whichever the
// policy), and robot::InvalidParameter for an unregistered policy.
[[nodiscard]] int chooseOrientation(const Eigen::VectorXd& mean, const Eigen::VectorXd& stddev,
                                    const AcquisitionSettings& settings, std::mt19937_64& rng);
[[nodiscard]] int chooseSection(const Eigen::VectorXd& mean, const Eigen::VectorXd& stddev,
                                const AcquisitionSettings& settings, std::mt19937_64& rng);

// The full step: orientation from `scores`, then that orientation's section scores from the
// samples, then the section. Throws as the choices above, and std::invalid_argument for
// scores of another orientation grid than the model's.
[[nodiscard]] SectionChoice acquire(const FitScorerModel& model, const OrientationScores& scores,
                                    const SurfaceSamples& samples,
                                    const AcquisitionSettings& settings, std::mt19937_64& rng);
[[nodiscard]] SectionChoice acquire(const FitScorer& scorer, const OrientationScores& scores,
                                    const SurfaceSamples& samples,
                                    const AcquisitionSettings& settings, std::mt19937_64& rng);

// The orientation with the highest fit probability (ties: higher mean score): what to insert
// with once the exploration stops.
[[nodiscard]] int bestOrientation(const OrientationScores& scores);

// The paper's initial grasps: 12 azimuths x 6 polar angles of the first explored section's
// axis (polar (j + 1/2) 30 degrees, azimuth 30 k degrees), each explored through the centre
// (height 0), before anything is known about the object.
struct InitialSection {
  Eigen::Quaterniond orientation;  // world <- object
  OrientationAngles angles;
  double section_height = 0.0;
};
[[nodiscard]] std::vector<InitialSection> initialSections(int azimuths = 12, int polar_angles = 6);

}  // namespace tactex::estimation
