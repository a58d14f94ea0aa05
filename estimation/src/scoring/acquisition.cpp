#include "tactex/estimation/scoring/acquisition.hpp"

#include <cmath>
#include <memory>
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

// Every policy refuses a bad lambda, whether it reads it or not. The range is the settings'
// own; the words are the acquisition's.
void requireLambda(const AcquisitionSettings& settings) {
  static const robot::ValueRange range = AcquisitionSettings::parameters().info("lambda").range;
  if (!range.contains(settings.lambda)) {
    throw std::invalid_argument("acquisition: lambda " + std::to_string(settings.lambda) +
                                ", expected a finite value >= 0");
  }
}

void requireWithin(const PolicyChoice& choice, Eigen::Index n, const AcquisitionSettings& settings,
                   const char* what) {
  if (choice.index < 0 || choice.index >= n) {
    throw std::logic_error("acquisition: policy '" + settings.policy + "' chose " + what + " " +
                           std::to_string(choice.index) + " of " + std::to_string(n));
  }
}

PolicyChoice orientationChoice(const AcquisitionPolicy& policy, const Eigen::VectorXd& mean,
                               const Eigen::VectorXd& stddev, const AcquisitionSettings& settings,
                               std::mt19937_64& rng) {
  const PolicyChoice choice = policy.chooseOrientation(mean, stddev, rng);
  requireWithin(choice, mean.size(), settings, "orientation");
  return choice;
}

PolicyChoice sectionChoice(const AcquisitionPolicy& policy, const Eigen::VectorXd& mean,
                           const Eigen::VectorXd& stddev, const AcquisitionSettings& settings,
                           std::mt19937_64& rng) {
  requireStatistics(mean, stddev, "section");
  const PolicyChoice choice = policy.chooseSection(mean, stddev, rng);
  requireWithin(choice, mean.size(), settings, "section");
  return choice;
}

// The policy the settings name, once they are known to be usable.
std::unique_ptr<AcquisitionPolicy> policyFor(const AcquisitionSettings& settings) {
  requireLambda(settings);
  return acquisitionPolicies().create(settings);
}

}  // namespace

int chooseOrientation(const Eigen::VectorXd& mean, const Eigen::VectorXd& stddev,
                      const AcquisitionSettings& settings, std::mt19937_64& rng) {
  requireStatistics(mean, stddev, "orientation");
  return orientationChoice(*policyFor(settings), mean, stddev, settings, rng).index;
}

int chooseSection(const Eigen::VectorXd& mean, const Eigen::VectorXd& stddev,
                  const AcquisitionSettings& settings, std::mt19937_64& rng) {
  requireStatistics(mean, stddev, "section");
  return sectionChoice(*policyFor(settings), mean, stddev, settings, rng).index;
}

SectionChoice acquire(const FitScorerModel& model, const OrientationScores& scores,
                      const SurfaceSamples& samples, const AcquisitionSettings& settings,
                      std::mt19937_64& rng) {
  const OrientationGrid& grid = model.orientations();
  if (scores.size() != grid.size()) {
    throw std::invalid_argument("acquisition: " + std::to_string(scores.size()) +
                                " orientation scores for a grid of " + std::to_string(grid.size()));
  }
  requireStatistics(scores.mean, scores.stddev, "orientation");
  const std::unique_ptr<AcquisitionPolicy> policy = policyFor(settings);
  SectionChoice choice;
  choice.policy = acquisitionPolicies().canonicalName(settings.policy);
  choice.lambda = settings.lambda;
  const PolicyChoice o = orientationChoice(*policy, scores.mean, scores.stddev, settings, rng);
  const SectionScores sections = model.scoreSections(samples, o.index);
  const PolicyChoice l = sectionChoice(*policy, sections.mean, sections.stddev, settings, rng);
  choice.orientation_index = o.index;
  choice.tilt_index = grid.tiltOf(o.index);
  choice.axial_index = grid.axialOf(o.index);
  choice.orientation = grid.quaternion(o.index);
  choice.angles = grid.angles(o.index);
  choice.section_index = l.index;
  choice.section_height = sections.height[l.index];
  choice.section_width = sections.slab_width;
  choice.orientation_mean = scores.mean[o.index];
  choice.orientation_stddev = scores.stddev[o.index];
  choice.orientation_fit_probability = scores.fit_probability[o.index];
  choice.orientation_acquisition = o.value;
  choice.section_mean = sections.mean[l.index];
  choice.section_stddev = sections.stddev[l.index];
  choice.section_acquisition = l.value;
  return choice;
}

SectionChoice acquire(const FitScorer& scorer, const OrientationScores& scores,
                      const SurfaceSamples& samples, const AcquisitionSettings& settings,
                      std::mt19937_64& rng) {
  return acquire(scorer.model(), scores, samples, settings, rng);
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
  out.reserve(static_cast<std::size_t>(azimuths) * static_cast<std::size_t>(polar_angles));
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
