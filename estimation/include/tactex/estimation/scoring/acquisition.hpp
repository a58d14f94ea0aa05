// Which section to explore next (paper eq. 5 and 6) and the baselines it is compared with.
//
//   orientation* = argmax_o  mu(S_ori)(o) + lambda sigma(S_ori)(o)              (eq. 5)
//   section*     = argmax_l -mu(S_section)(o*, l) + lambda sigma(S_section)(o*, l) (eq. 6)
// Scores are in metres, so lambda is dimensionless here (the paper's 500 was in its own
// units). The default 1 needed the fewest steps of lambda 0.25-4 on 24 held-out tasks in
// paper mode (bench/lambda_sweep.cpp; README "Tuning and comparing exploration policies").
// Baselines: exploit-only is lambda = 0 (ties broken by sigma: the lambda -> 0+ limit);
// explore-only takes the largest sigma (ties broken by the UCB term: the lambda -> infinity
// limit), so with zero variance it agrees with the others; random draws uniformly from the
// caller's generator.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <random>
#include <string>
#include <vector>

#include "tactex/estimation/belief/surface_samples.hpp"
#include "tactex/estimation/scoring/fit_scorer.hpp"
#include "tactex/estimation/scoring/orientation_grid.hpp"

namespace tactex::estimation {

enum class Policy { kUcb, kExploitOnly, kExploreOnly, kRandom };

// "ucb" (also "bo"), "exploit", "explore", "random"; throws std::invalid_argument otherwise.
[[nodiscard]] Policy policyFromName(const std::string& name);
[[nodiscard]] std::string policyName(Policy policy);

struct AcquisitionSettings {
  Policy policy = Policy::kUcb;
  double lambda = 1.0;  // only used by kUcb; finite and >= 0 (1: tuned, see above)
};

// What the acquisition chose and why: a plain value (no references into the scorer), so a
// behaviour-tree node can put it on the blackboard.
struct SectionChoice {
  Policy policy = Policy::kUcb;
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

// Index choices on score statistics alone. Throw std::invalid_argument for empty scores, a
// non-finite or negative lambda (kUcb), or statistics of mismatched sizes.
[[nodiscard]] int chooseOrientation(const Eigen::VectorXd& mean, const Eigen::VectorXd& stddev,
                                    const AcquisitionSettings& settings, std::mt19937_64& rng);
[[nodiscard]] int chooseSection(const Eigen::VectorXd& mean, const Eigen::VectorXd& stddev,
                                const AcquisitionSettings& settings, std::mt19937_64& rng);

// The full step: orientation from `scores`, then that orientation's section scores from the
// samples, then the section.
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
