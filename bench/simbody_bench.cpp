// Real-time factor of the Simbody world while the rollers turn the object (both at pi rad/s,
// the way that rotates it), frames of 10 ms with tactile maps. Counters:
//   real_time_factor  simulated seconds per second of this process's CPU time (>= 1 is the
//                     target; on an idle core wall and CPU time agree)
//   faces             object mesh faces
// Objects: a 30 mm box meshed with 13 x 13 quads per face (2028 faces) and canonical task 0
// from the object generator (marching-cubes mesh of an SDF union).
#include <benchmark/benchmark.h>

#include <array>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/simbody_world.hpp"

namespace {

using tactex::robot::HoleContour;
using tactex::robot::TriangleMesh;

// A box of full size `size` with n x n quads on each face (12 n^2 triangles).
TriangleMesh gridBox(double size, int n) {
  std::map<std::array<int, 3>, int> index_of;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> faces;
  auto vertex = [&](const std::array<int, 3>& p) {
    const auto found = index_of.find(p);
    if (found != index_of.end()) return found->second;
    vertices.push_back(size *
                       (Eigen::Vector3d(p[0], p[1], p[2]) / n - Eigen::Vector3d::Constant(0.5)));
    return index_of[p] = static_cast<int>(vertices.size()) - 1;
  };
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int high = 0; high <= 1; ++high) {
      for (int a = 0; a < n; ++a) {
        for (int b = 0; b < n; ++b) {
          auto corner = [&](int da, int db) {
            std::array<int, 3> p{};
            p[axis] = high * n;
            p[u] = a + da;
            p[v] = b + db;
            return vertex(p);
          };
          const int c00 = corner(0, 0), c10 = corner(1, 0), c11 = corner(1, 1), c01 = corner(0, 1);
          if (high) {
            faces.emplace_back(c00, c10, c11);
            faces.emplace_back(c00, c11, c01);
          } else {
            faces.emplace_back(c00, c11, c10);
            faces.emplace_back(c00, c01, c11);
          }
        }
      }
    }
  }
  TriangleMesh mesh;
  mesh.vertices.resize(3, static_cast<int>(vertices.size()));
  for (size_t i = 0; i < vertices.size(); ++i)
    mesh.vertices.col(static_cast<int>(i)) = vertices[i];
  mesh.faces.resize(3, static_cast<int>(faces.size()));
  for (size_t i = 0; i < faces.size(); ++i)
    mesh.faces.col(static_cast<int>(i)) = faces[i];
  return mesh;
}

void rollObject(benchmark::State& state, const TriangleMesh& mesh,
                const tactex::sim::SimbodyWorldOptions& options = {}) {
  tactex::sim::WorldConfig config;
  try {
    tactex::sim::SimbodyWorld world(config, mesh, Eigen::Quaterniond::Identity(),
                                    HoleContour::circle(0.02), options);
    tactex::robot::RollerGrasper& grasper = world.grasper();
    tactex::robot::JointRates rates;
    rates.roll = {3.141592653589793, 3.141592653589793};
    grasper.commandJointRates(rates);
    constexpr double kFrame = 0.01;
    for (auto _ : state) {
      benchmark::DoNotOptimize(grasper.step(kFrame));
    }
    state.counters["real_time_factor"] = benchmark::Counter(
        kFrame * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["faces"] = mesh.faceCount();
  } catch (const std::exception& error) {
    state.SkipWithError(error.what());
  }
}

void BM_SimbodyRollBox2028Faces(benchmark::State& state) {
  rollObject(state, gridBox(0.03, 13));
}
BENCHMARK(BM_SimbodyRollBox2028Faces)->Unit(benchmark::kMillisecond)->Iterations(200);

void BM_SimbodyRollCanonicalObject0(benchmark::State& state) {
  rollObject(state, tactex::sim::canonicalTask(0).mesh);
}
BENCHMARK(BM_SimbodyRollCanonicalObject0)->Unit(benchmark::kMillisecond)->Iterations(200);

// The same object at a looser integrator accuracy (the rolled angle moved by under 0.1 degree
// per revolution between 1e-3 and 1e-2 on the box).
void BM_SimbodyRollCanonicalObject0Accuracy1em2(benchmark::State& state) {
  tactex::sim::SimbodyWorldOptions options;
  options.accuracy = 1e-2;
  rollObject(state, tactex::sim::canonicalTask(0).mesh, options);
}
BENCHMARK(BM_SimbodyRollCanonicalObject0Accuracy1em2)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(200);

}  // namespace

BENCHMARK_MAIN();
