// Insertion tasks: an object, a target orientation and the hole cut for it, accepted only when
// the hole admits one orientation family. The canonical 15 (fixed seeds) are the evaluation
// set; any other seed gives another task the same way.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "tactex/geometry/triangle_mesh.hpp"
#include "tactex/robot/hole_contour.hpp"
#include "tactex/sim/hole_generator.hpp"
#include "tactex/sim/object_generator.hpp"

namespace tactex::sim {

struct InsertionTask {
  std::uint64_t seed = 0;
  int attempt = 0;              // sub-seed of the accepted object draw (0 for the canonical set)
  geometry::TriangleMesh mesh;  // object frame, origin at the volume centroid
  Eigen::Quaterniond target = Eigen::Quaterniond::Identity();  // world <- object that fits
  robot::HoleContour hole = robot::HoleContour::circle(0.01);
  FitFamilyReport fit;  // the acceptance check's numbers
};

struct TaskOptions {
  ObjectGeneratorOptions object;
  HoleOptions hole;
  FitFamilyOptions fit;
  int target_candidates = 32;  // target orientations tried per object
  // About 1 object draw in 150 has a target whose hole admits one family at the default
  // tolerance (seeds 11-25 took 6-538 draws), so 4,000 fail about once in 10^11.
  int max_attempts = 4000;
};

// Draws (object, target orientation) from the sub-seed (seed, attempt) for attempt = 0, 1, ...
// until the hole admits one orientation family; each object is tried with up to
// target_candidates uniformly drawn target orientations before the next draw. Throws
// std::runtime_error after max_attempts.
[[nodiscard]] InsertionTask generateTask(std::uint64_t seed, const TaskOptions& options = {});

// The generator for sub-seed (seed, attempt), as generateTask uses it.
[[nodiscard]] std::mt19937_64 taskGenerator(std::uint64_t seed, int attempt);

// The one draw (seed, attempt) of generateTask: the task if that draw is accepted.
[[nodiscard]] std::optional<InsertionTask> drawTask(std::uint64_t seed, int attempt,
                                                    const TaskOptions& options = {});

// The evaluation set: generateTask of seeds 11-25, each drawn directly at the attempt it is
// accepted at (canonicalAttempts()).
[[nodiscard]] const std::vector<std::uint64_t>& canonicalSeeds();
[[nodiscard]] const std::vector<int>& canonicalAttempts();
[[nodiscard]] InsertionTask canonicalTask(int index);  // index 0..14
[[nodiscard]] std::vector<InsertionTask> canonicalTasks();

}  // namespace tactex::sim
