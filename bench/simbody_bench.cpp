// Real-time factor of the Simbody world while the rollers turn the object (both at pi rad/s,
// the way that rotates it), frames of 10 ms with tactile maps. Counters:
//   real_time_factor  simulated seconds per second of this process's CPU time (>= 1 is the
//                     target; on an idle core wall and CPU time agree)
//   faces             object mesh faces
// Objects: a 30 mm box meshed with 13 x 13 quads per face (2028 faces) and canonical task 0
// from the object generator (marching-cubes mesh of an SDF union).
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>

#include "tactex/geometry/mesh_primitives.hpp"
#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/simbody_world.hpp"

namespace {

using tactex::geometry::TriangleMesh;

void rollObject(benchmark::State& state, const TriangleMesh& mesh,
                const tactex::sim::SimbodyWorldOptions& options = {}) {
  tactex::sim::WorldConfig config;
  try {
    tactex::sim::SimbodyWorld world(config, mesh, Eigen::Quaterniond::Identity(), options);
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
  rollObject(state, tactex::geometry::boxMesh(Eigen::Vector3d::Constant(0.03), 13));
}
BENCHMARK(BM_SimbodyRollBox2028Faces)->Unit(benchmark::kMillisecond)->Iterations(200);

void BM_SimbodyRollCanonicalObject0(benchmark::State& state) {
  rollObject(state, tactex::sim::canonicalTask(0).mesh);
}
BENCHMARK(BM_SimbodyRollCanonicalObject0)->Unit(benchmark::kMillisecond)->Iterations(200);

// The same object with the stiffer friction law and integrator order used before (transition
// velocity 5e-4 m/s, BDF order up to 5), for the ratio.
void BM_SimbodyRollCanonicalObject0StifferFriction(benchmark::State& state) {
  tactex::sim::SimbodyWorldOptions options;
  options.transition_velocity = 5e-4;
  options.max_bdf_order = 5;
  rollObject(state, tactex::sim::canonicalTask(0).mesh, options);
}
BENCHMARK(BM_SimbodyRollCanonicalObject0StifferFriction)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(200);

}  // namespace

BENCHMARK_MAIN();
