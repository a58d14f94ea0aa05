// Files of the shape belief: PLY of the cloud and of the mean mesh with the posterior standard
// deviation per vertex, the hyperparameters as JSON, and one call that fits a cloud and writes
// all of them (what `tactex reconstruct CLOUD --out DIR` needs).
#pragma once

#include <Eigen/Core>
#include <random>
#include <string>

#include "tactex/estimation/belief/shape_belief.hpp"
#include "tactex/geometry/triangle_mesh.hpp"

namespace tactex::estimation {

void writeHyperparametersJson(const std::string& path, const ShapeBelief& belief);

struct BeliefExportOptions {
  ShapeBeliefOptions belief;
  int mesh_azimuths = 80;  // latitude-longitude grid of the mean mesh (80 x 50 + 2 poles)
  int mesh_rings = 50;
};

struct BeliefExport {
  std::string mean_mesh_path;        // mean_mesh.ply: mean surface, std per vertex
  std::string cloud_path;            // cloud.ply: the input points, posterior std at each
  std::string hyperparameters_path;  // hyperparameters.json
  GpHyperparameters hyperparameters;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double log_marginal_likelihood = 0.0;
};

// Fits a belief to `cloud` (3 x N, any frame and unit consistent with metres) and writes the
// three files into `directory` (created if missing); the PLY files hold the posterior standard
// deviation per vertex as the property `std` (m). Throws std::invalid_argument for a bad cloud
// or a PLY file that cannot be written, and std::runtime_error when the JSON file cannot be.
BeliefExport fitAndExportBelief(const Eigen::Matrix3Xd& cloud, const std::string& directory,
                                std::mt19937_64& rng, const BeliefExportOptions& options = {});

}  // namespace tactex::estimation
