#include "tactex/estimation/belief/belief_io.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <stdexcept>

#include "tactex/estimation/belief/direction_grid.hpp"
#include "tactex/geometry/mesh_file.hpp"

namespace tactex::estimation {
namespace {

std::ofstream openForWriting(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot open " + path + " for writing");
  out << std::setprecision(17);
  return out;
}

void finish(std::ofstream& out, const std::string& path) {
  out.flush();
  if (!out) throw std::runtime_error("failed writing " + path);
}

Eigen::VectorXd standardDeviationAt(const ShapeBelief& belief, const Eigen::Matrix3Xd& points) {
  Eigen::VectorXd mean, variance;
  belief.predict(points.colwise() - belief.centre(), mean, variance);
  return variance.cwiseSqrt();
}

}  // namespace

void writeHyperparametersJson(const std::string& path, const ShapeBelief& belief) {
  const GpHyperparameters& h = belief.hyperparameters();
  std::ofstream out = openForWriting(path);
  out << "{\n  \"kernel\": \"" << toString(belief.model().kernel) << "\",\n"
      << "  \"kernel_distance\": \"chordal distance of unit directions\",\n"
      << "  \"noise\": \"" << belief.options().noise << "\",\n"
      << "  \"length_scale\": " << h.length_scale << ",\n"
      << "  \"signal_variance_m2\": " << h.signal_variance << ",\n"
      << "  \"noise_variance_m2\": " << h.noise_variance << ",\n"
      << "  \"mean_radius_m\": " << h.mean << ",\n"
      << "  \"centre_m\": [" << belief.centre()(0) << ", " << belief.centre()(1) << ", "
      << belief.centre()(2) << "],\n"
      << "  \"points\": " << belief.pointCount() << ",\n"
      << "  \"log_marginal_likelihood\": " << belief.logMarginalLikelihood() << "\n}\n";
  finish(out, path);
}

BeliefExport fitAndExportBelief(const Eigen::Matrix3Xd& cloud, const std::string& directory,
                                std::mt19937_64& rng, const BeliefExportOptions& options) {
  ShapeBelief belief(options.belief);
  belief.fit(cloud, rng);
  std::filesystem::create_directories(directory);
  const std::filesystem::path dir(directory);
  BeliefExport result;
  result.mean_mesh_path = (dir / "mean_mesh.ply").string();
  result.cloud_path = (dir / "cloud.ply").string();
  result.hyperparameters_path = (dir / "hyperparameters.json").string();

  const DirectionGrid grid = DirectionGrid::latLong(options.mesh_azimuths, options.mesh_rings);
  const geometry::TriangleMesh mesh = belief.meanMesh(grid);
  Eigen::VectorXd mean, variance;
  belief.predict(grid.directions(), mean, variance);
  geometry::writePly(result.mean_mesh_path, mesh.vertices, mesh.faces,
                     {{"std", variance.cwiseSqrt()}});
  geometry::writePly(result.cloud_path, cloud, Eigen::Matrix3Xi(),
                     {{"std", standardDeviationAt(belief, cloud)}});
  writeHyperparametersJson(result.hyperparameters_path, belief);
  result.hyperparameters = belief.hyperparameters();
  result.centre = belief.centre();
  result.log_marginal_likelihood = belief.logMarginalLikelihood();
  return result;
}

}  // namespace tactex::estimation
