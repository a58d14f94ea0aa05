// Insertion tasks: an object, a target orientation and the hole cut for it, accepted only when
// the hole admits one orientation family. The canonical 15 (fixed seeds) are the evaluation
// set; any other seed gives another task the same way.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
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
  // About 1 object draw in 27 has a target whose hole admits one family at the default
  // tolerance (held-out seeds 1000-1023 took 0-102 attempts), so 500 fail once in 10^8.
  int max_attempts = 500;
};

// Draws (object, target orientation) from the sub-seed (seed, attempt) for attempt = 0, 1, ...
// until the hole admits one orientation family; each object is tried with up to
// target_candidates uniformly drawn target orientations before the next draw. Throws
// std::runtime_error after max_attempts.
[[nodiscard]] InsertionTask generateTask(std::uint64_t seed, const TaskOptions& options = {});

// The generator for sub-seed (seed, attempt), as generateTask uses it.
[[nodiscard]] std::mt19937_64 taskGenerator(std::uint64_t seed, int attempt);

// The evaluation set: 15 seeds whose first draw is accepted.
[[nodiscard]] const std::vector<std::uint64_t>& canonicalSeeds();
[[nodiscard]] InsertionTask canonicalTask(int index);  // index 0..14
[[nodiscard]] std::vector<InsertionTask> canonicalTasks();

}  // namespace tactex::sim
