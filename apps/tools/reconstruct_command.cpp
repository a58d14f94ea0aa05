// `tactex reconstruct`: fit the shape belief to a point cloud, or run the whole tactile chain
// (odometry, ICP, loop closure, pose graph) on recorded frames first.
#include <filesystem>
#include <iostream>
#include <random>
#include <string>

#include "cli_args.hpp"
#include "tactex/estimation/belief/belief_io.hpp"
#include "tactex/estimation/belief/point_cloud_io.hpp"
#include "tactex/estimation/reconstruction/tactile_reconstructor.hpp"
#include "tactex/executive/json.hpp"
#include "tactex/geometry/mesh_file.hpp"
#include "tactex/robot/frame_log.hpp"
#include "tool_commands.hpp"

namespace tactex::cli {

const char* const kReconstructHelp =
    "usage: tactex reconstruct CLOUD.ply|CLOUD.pcd --out DIR [--seed S]\n"
    "       tactex reconstruct --frames DIR --out DIR [--seed S]\n"
    "\n"
    "Fits the Gaussian-process shape belief (hyperparameters by maximum marginal likelihood)\n"
    "and writes into --out: mean_mesh.ply (mean surface, in the input's frame and units, with\n"
    "the posterior standard deviation as the vertex property 'std'), cloud.ply (the fitted\n"
    "points with their std) and hyperparameters.json. With --frames, DIR/frames.bin (as\n"
    "`tactex sim roll` writes it) is first turned into an object-frame cloud by back-projection,\n"
    "rolling odometry, ICP, loop closure and pose-graph optimization; that cloud is also\n"
    "written as reconstructed_cloud.ply. --seed seeds the hyperparameter restarts (default 1).\n"
    "The dense linear algebra runs on one thread (OPENBLAS_NUM_THREADS overrides it).\n";

int runReconstruct(const std::vector<std::string>& args) {
  const ParsedArgs parsed = parseArgs(args, {"--out", "--frames", "--seed"}, {});
  const auto out = parsed.value("--out");
  if (!out) throw UsageError("--out is required");
  const auto frames_dir = parsed.value("--frames");
  if (frames_dir.has_value() == (parsed.positional.size() == 1)) {
    throw UsageError("expected either one CLOUD file or --frames DIR");
  }
  if (parsed.positional.size() > 1) throw UsageError("expected one CLOUD file");
  std::filesystem::create_directories(*out);

  Eigen::Matrix3Xd cloud;
  std::string source;
  std::string chain;
  if (frames_dir) {
    source = (std::filesystem::path(*frames_dir) / "frames.bin").string();
    const robot::FrameLog log = robot::readFrameLog(source);
    const estimation::FrameReconstruction result =
        estimation::reconstructFromFrames(log.frames, log.model);
    cloud = result.cloud;
    geometry::writePly((std::filesystem::path(*out) / "reconstructed_cloud.ply").string(), cloud);
    chain = ", \"frames\": " + std::to_string(log.frames.size()) +
            ", \"keyframes\": " + std::to_string(result.keyframe_poses.size()) +
            ", \"loop_closures\": " + std::to_string(result.summary.loop_closures);
  } else {
    source = parsed.positional[0];
    cloud = estimation::readPointCloud(source);
  }
  std::mt19937_64 rng(parsed.count("--seed", 1));
  const estimation::BeliefExport belief = estimation::fitAndExportBelief(cloud, *out, rng);
  const estimation::GpHyperparameters& h = belief.hyperparameters;
  std::cout << "{\"command\": \"reconstruct\", \"source\": " << bt::jsonQuote(source)
            << ", \"points\": " << cloud.cols() << chain << ", \"length_scale\": " << h.length_scale
            << ", \"signal_variance\": " << h.signal_variance
            << ", \"noise_variance\": " << h.noise_variance << ", \"mean_radius\": " << h.mean
            << ", \"log_marginal_likelihood\": " << belief.log_marginal_likelihood
            << ", \"out\": " << bt::jsonQuote(*out) << "}\n";
  return 0;
}

}  // namespace tactex::cli
