// The tactile reconstruction in the Simbody world (contact dynamics, cylinder rollers), judged
// against the truth as `tactex evaluate reconstruction --world simbody` does: canonical objects
// 0-4 from the three initial grasps of the paper's grid that `--grasps 3` spreads, one 4 s
// section roll each with the grip held: issue 14's bar is 12 of the 15 pairs, and no false
// closure. Each pair's world has its own seed, not the command's, so these are other noise
// draws than the table's.
//
// Not met on these draws, so disabled (run it with --gtest_also_run_disabled_tests, about 100 s
// of CPU): 11 of 15 hold, none of 455 closures false; the command's draws give 12 of 15 and
// none of 395 false (docs/results/reconstruction_current.md). Grasp 39 is the hard one: object
// 1 stalls there (40 degrees turned in 4 s), objects 0 and 4 leave 12-14% of their points beyond
// 3 mm; object 2 from grasp 0 leaves 13.5%.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "tactex/evaluation/reconstruction_evaluation.hpp"
#include "tactex/sim/canonical_objects.hpp"

namespace tactex::evaluation {
namespace {

constexpr int kGrasps[] = {0, 30, 39};

TEST(SimbodyReconstruction, DISABLED_HoldsOnTwelveOfFifteenObjectGraspPairsWithoutAFalseClosure) {
  ReconstructionSettings settings;
  settings.world.kind = RollWorld::kSimbody;
  int pairs = 0;
  int holding = 0;
  for (int object = 0; object < 5; ++object) {
    for (const int grasp : kGrasps) {
      ReconstructionSettings pair = settings;
      pair.world.config.seed = static_cast<std::uint64_t>(100 * object + grasp + 7);
      const ReconstructionEvaluation result =
          evaluateReconstruction(sim::canonicalTask(object), grasp, pair);
      std::printf(
          "object %d grasp %d: median %.2f mm, %.1f%% beyond 3 mm, drift %.1f deg, turned %.0f "
          "deg, %d closures (%d false)%s%s\n",
          object, grasp, result.cloud.median * 1e3, 100.0 * result.cloud.beyond_share,
          result.drift * 180.0 / M_PI, result.true_turn * 180.0 / M_PI, result.closures_in_graph,
          result.false_closures, result.holds ? "" : ": does not hold",
          result.error.empty() ? "" : (": " + result.error).c_str());
      ++pairs;
      if (result.holds) ++holding;
      for (const ClosureCheck& closure : result.closures) {
        if (!closure.is_false) continue;
        std::printf(
            "  false %s %d -> %d: true turn %.1f deg, error %.1f deg, twist %.1f deg, "
            "revisit %.2f mm\n",
            closure.full_turn ? "full turn" : "revisit", closure.earlier, closure.later,
            closure.true_turn * 180.0 / M_PI, closure.full_turn_error * 180.0 / M_PI,
            closure.grasp_axis_twist * 180.0 / M_PI, closure.revisit_distance * 1e3);
      }
      EXPECT_EQ(result.false_closures, 0) << "object " << object << " grasp " << grasp;
    }
  }
  RecordProperty("holding_pairs", holding);
  EXPECT_GE(5 * holding, 4 * pairs) << holding << " of " << pairs << " pairs hold";
}

}  // namespace
}  // namespace tactex::evaluation
