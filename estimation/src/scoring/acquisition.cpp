#include "tactex/estimation/scoring/acquisition.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tactex::estimation {
namespace {

void requireStatistics(const Eigen::VectorXd& mean, const Eigen::VectorXd& stddev,
                       const char* what) {
  if (mean.size() == 0) {
    throw std::invalid_argument(std::string("acquisition: no ") + what + " scores to choose from");
  }
  if (mean.size() != stddev.size()) {
    throw std::invalid_argument(std::string("acquisition: ") + what + " means (" +
                                std::to_string(mean.size()) + ") and deviations (" +
                                std::to_string(stddev.size()) + ") differ in size");
  }
}

void requireLambda(const AcquisitionSettings& settings) {
  if (!std::isfinite(settings.lambda) || settings.lambda < 0.0) {
    throw std::invalid_argument("acquisition: lambda " + std::to_string(settings.lambda) +
                                ", expected a finite value >= 0");
  }
}

// Index of the largest (primary, secondary) pair in lexicographic order; first on full ties.
template <typename Primary, typename Secondary>
int argmaxLexicographic(Eigen::Index n, Primary primary, Secondary secondary) {
  int best = 0;
  for (int i = 1; i < n; ++i) {
    const double p = primary(i);
    const double q = primary(best);
    if (p > q || (p == q && secondary(i) > secondary(best))) best = i;
  }
  return best;
}

// `sign` is +1 for orientations (high mean is good) and -1 for sections (eq. 6 seeks the
// section most likely to interfere).
int choose(const Eigen::VectorXd& mean, const Eigen::VectorXd& stddev,
           const AcquisitionSettings& settings, std::mt19937_64& rng, double sign) {
  requireLambda(settings);
  const Eigen::Index n = mean.size();
  const auto exploit = [&](Eigen::Index i) { return sign * mean[i]; };
  const auto explore = [&](Eigen::Index i) { return stddev[i]; };
  switch (settings.policy) {
    case Policy::kUcb: {
      const double lambda = settings.lambda;
      return argmaxLexicographic(
          n, [&](Eigen::Index i) { return exploit(i) + lambda * explore(i); }, explore);
    }
    case Policy::kExploitOnly:
      return argmaxLexicographic(n, exploit, explore);
    case Policy::kExploreOnly:
      return argmaxLexicographic(n, explore, exploit);
    case Policy::kRandom:
      return static_cast<int>(std::uniform_int_distribution<Eigen::Index>(0, n - 1)(rng));
  }
  throw std::invalid_argument("acquisition: unknown policy");
}

double acquisitionValue(const AcquisitionSettings& settings, double mean, double stddev,
                        double sign) {
  switch (settings.policy) {
    case Policy::kUcb:
      return sign * mean + settings.lambda * stddev;
    case Policy::kExploitOnly:
      return sign * mean;
    case Policy::kExploreOnly:
      return stddev;
    case Policy::kRandom:
      return 0.0;
  }
  return 0.0;
}

}  // namespace

Policy policyFromName(const std::string& name) {
  if (name == "ucb" || name == "bo") return Policy::kUcb;
  if (name == "exploit") return Policy::kExploitOnly;
  if (name == "explore") return Policy::kExploreOnly;
  if (name == "random") return Policy::kRandom;
  throw std::invalid_argument("acquisition: unknown policy '" + name +
                              "', expected one of ucb (or bo), exploit, explore, random");
}

std::string policyName(Policy policy) {
  switch (policy) {
    case Policy::kUcb:
      return "ucb";
    case Policy::kExploitOnly:
      return "exploit";
    case Policy::kExploreOnly:
      return "explore";
    case Policy::kRandom:
      return "random";
  }
  return "unknown";
}

int chooseOrientation(const Eigen::VectorXd& mean, const Eigen::VectorXd& stddev,
                      const AcquisitionSettings& settings, std::mt19937_64& rng) {
  requireStatistics(mean, stddev, "orientation");
  return choose(mean, stddev, settings, rng, 1.0);
}

int chooseSection(const Eigen::VectorXd& mean, const Eigen::VectorXd& stddev,
                  const AcquisitionSettings& settings, std::mt19937_64& rng) {
  requireStatistics(mean, stddev, "section");
  return choose(mean, stddev, settings, rng, -1.0);
}

SectionChoice acquire(const FitScorer& scorer, const OrientationScores& scores,
                      const SurfaceSamples& samples, const AcquisitionSettings& settings,
                      std::mt19937_64& rng) {
  const OrientationGrid& grid = scorer.orientations();
  if (scores.size() != grid.size()) {
    throw std::invalid_argument("acquisition: " + std::to_string(scores.size()) +
                                " orientation scores for a grid of " + std::to_string(grid.size()));
  }
  SectionChoice choice;
  choice.policy = settings.policy;
  choice.lambda = settings.lambda;
  const int o = chooseOrientation(scores.mean, scores.stddev, settings, rng);
  const SectionScores sections = scorer.scoreSections(samples, o);
  const int l = chooseSection(sections.mean, sections.stddev, settings, rng);
  choice.orientation_index = o;
  choice.tilt_index = grid.tiltOf(o);
  choice.axial_index = grid.axialOf(o);
  choice.orientation = grid.quaternion(o);
  choice.angles = grid.angles(o);
  choice.section_index = l;
  choice.section_height = sections.height[l];
  choice.section_width = sections.slab_width;
  choice.orientation_mean = scores.mean[o];
  choice.orientation_stddev = scores.stddev[o];
  choice.orientation_fit_probability = scores.fit_probability[o];
  choice.orientation_acquisition =
      acquisitionValue(settings, scores.mean[o], scores.stddev[o], 1.0);
  choice.section_mean = sections.mean[l];
  choice.section_stddev = sections.stddev[l];
  choice.section_acquisition =
      acquisitionValue(settings, sections.mean[l], sections.stddev[l], -1.0);
  return choice;
}

int bestOrientation(const OrientationScores& scores) {
  if (scores.size() == 0) throw std::invalid_argument("acquisition: no orientation scores");
  return argmaxLexicographic(
      scores.size(), [&](Eigen::Index i) { return scores.fit_probability[i]; },
      [&](Eigen::Index i) { return scores.mean[i]; });
}

std::vector<InitialSection> initialSections(int azimuths, int polar_angles) {
  if (azimuths < 1 || polar_angles < 1) {
    throw std::invalid_argument("initialSections: " + std::to_string(azimuths) + " x " +
                                std::to_string(polar_angles) + " grasps, expected >= 1 each");
  }
  std::vector<InitialSection> out;
  out.reserve(static_cast<std::size_t>(azimuths * polar_angles));
  for (int j = 0; j < polar_angles; ++j) {
    const double polar = M_PI * (j + 0.5) / polar_angles;
    for (int k = 0; k < azimuths; ++k) {
      const double azimuth = 2.0 * M_PI * k / azimuths;
      const Eigen::Vector3d axis(std::sin(polar) * std::cos(azimuth),
                                 std::sin(polar) * std::sin(azimuth), std::cos(polar));
      InitialSection grasp;
      grasp.orientation = Eigen::Quaterniond(tiltForAxis(axis)).normalized();
      grasp.angles.tilt_polar = polar;
      grasp.angles.tilt_azimuth = std::atan2(axis.y(), axis.x());
      grasp.angles.axial = 0.0;
      out.push_back(grasp);
    }
  }
  return out;
}

}  // namespace tactex::estimation
