#include "tactex/sim/canonical_objects.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace tactex::sim {

namespace {

// Directions of the surface's principal axes, longest first (area-weighted spread of the
// triangle centroids about the origin, which is the volume centroid).
Eigen::Matrix3d principalAxes(const geometry::TriangleMesh& mesh) {
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f));
    const Eigen::Vector3d b = mesh.vertices.col(mesh.faces(1, f));
    const Eigen::Vector3d c = mesh.vertices.col(mesh.faces(2, f));
    const Eigen::Vector3d centre = (a + b + c) / 3.0;
    spread += 0.5 * (b - a).cross(c - a).norm() * centre * centre.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(spread);
  return solver.eigenvectors().rowwise().reverse();  // eigenvalues ascend; longest first
}

// Candidate target k: first the longest axis up, then the other way up (a peg is told apart
// from its tilts only when it is long along the insertion axis), then uniform directions.
// Every candidate gets a uniform turn about the axis.
Eigen::Quaterniond candidateTarget(std::mt19937_64& rng, const Eigen::Matrix3d& axes, int k) {
  const double spin = uniformIn(rng, 0.0, 2.0 * M_PI);
  Eigen::Vector3d up;
  if (k < 2) {
    up = (k == 0 ? 1.0 : -1.0) * axes.col(0);
  } else {
    up = uniformRotation(rng) * Eigen::Vector3d::UnitZ();
  }
  return Eigen::Quaterniond(orientationFromAxis(up, spin));
}

}  // namespace

std::mt19937_64 taskGenerator(std::uint64_t seed, int attempt) {
  // std::seed_seq's mixing is fixed by the standard, so a (seed, attempt) pair means the same
  // draws everywhere.
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(attempt)};
  return std::mt19937_64(sequence);
}

std::optional<InsertionTask> drawTask(std::uint64_t seed, int attempt, const TaskOptions& options) {
  std::mt19937_64 rng = taskGenerator(seed, attempt);
  GeneratedObject object = drawObject(rng, options.object);
  // Most views of a lumpy object are ambiguous within the tolerance (nearly mirror-symmetric,
  // or flat along the axis so that tilting barely changes the outline); try several targets
  // per object. A rejection is cheap: the check stops at the first far orientation that fits.
  const Eigen::Matrix3d axes = principalAxes(object.mesh);
  for (int candidate = 0; candidate < options.target_candidates; ++candidate) {
    const Eigen::Quaterniond target = candidateTarget(rng, axes, candidate);
    const Eigen::Matrix3d target_matrix = target.toRotationMatrix();
    robot::HoleContour hole = makeHole(object.mesh, target_matrix, options.hole);
    FitFamilyReport fit = checkFitFamily(object.mesh, hole, target_matrix, options.fit);
    if (fit.uniqueFamily()) {
      return InsertionTask{seed, attempt, std::move(object.mesh), target, std::move(hole), fit};
    }
  }
  return std::nullopt;
}

InsertionTask generateTask(std::uint64_t seed, const TaskOptions& options) {
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    if (auto task = drawTask(seed, attempt, options)) return std::move(*task);
  }
  throw std::runtime_error("generateTask: seed " + std::to_string(seed) + ": no object in " +
                           std::to_string(options.max_attempts) +
                           " draws has a hole that admits one orientation family");
}

// The tasks generateTask gives for seeds 11-25 with the default options, and the draw each was
// accepted at (found by running it), so that a canonical task is drawn once, not searched for.
const std::vector<std::uint64_t>& canonicalSeeds() {
  static const std::vector<std::uint64_t> seeds = {11, 12, 13, 14, 15, 16, 17, 18,
                                                   19, 20, 21, 22, 23, 24, 25};
  return seeds;
}

const std::vector<int>& canonicalAttempts() {
  static const std::vector<int> attempts = {458, 50,  537, 10,  5, 178, 313, 241,
                                            120, 226, 124, 184, 9, 381, 119};
  return attempts;
}

InsertionTask canonicalTask(int index) {
  const auto& seeds = canonicalSeeds();
  if (index < 0 || index >= static_cast<int>(seeds.size())) {
    throw std::invalid_argument("canonicalTask: index " + std::to_string(index) + ", expected 0.." +
                                std::to_string(seeds.size() - 1));
  }
  const auto i = static_cast<std::size_t>(index);
  auto task = drawTask(seeds[i], canonicalAttempts()[i], TaskOptions{});
  if (!task) {
    throw std::logic_error("canonicalTask: seed " + std::to_string(seeds[i]) + " draw " +
                           std::to_string(canonicalAttempts()[i]) +
                           " is no longer accepted: the generator changed, find the draws again");
  }
  return std::move(*task);
}

std::vector<InsertionTask> canonicalTasks() {
  std::vector<InsertionTask> tasks;
  tasks.reserve(canonicalSeeds().size());
  for (int i = 0; i < static_cast<int>(canonicalSeeds().size()); ++i) {
    tasks.push_back(canonicalTask(i));
  }
  return tasks;
}

}  // namespace tactex::sim
