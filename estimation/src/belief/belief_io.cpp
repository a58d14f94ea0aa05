#include "tactex/estimation/belief/belief_io.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <memory>
#include <stdexcept>

#include "tactex/estimation/belief/direction_grid.hpp"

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

void writePlyWithStd(const std::string& path, const Eigen::Matrix3Xd& vertices,
                     const Eigen::VectorXd& standard_deviation, const Eigen::Matrix3Xi& faces) {
  if (standard_deviation.size() != vertices.cols()) {
    throw std::invalid_argument("writePlyWithStd: " + std::to_string(vertices.cols()) +
                                " vertices but " + std::to_string(standard_deviation.size()) +
                                " standard deviations");
  }
  std::ofstream out = openForWriting(path);
  out << "ply\nformat ascii 1.0\ncomment tactex shape belief, metres\n"
      << "element vertex " << vertices.cols() << "\n"
      << "property double x\nproperty double y\nproperty double z\nproperty double std\n";
  if (faces.cols() > 0) {
    out << "element face " << faces.cols() << "\nproperty list uchar int vertex_indices\n";
  }
  out << "end_header\n";
  for (Eigen::Index i = 0; i < vertices.cols(); ++i) {
    out << vertices(0, i) << ' ' << vertices(1, i) << ' ' << vertices(2, i) << ' '
        << standard_deviation(i) << '\n';
  }
  for (Eigen::Index f = 0; f < faces.cols(); ++f) {
    out << "3 " << faces(0, f) << ' ' << faces(1, f) << ' ' << faces(2, f) << '\n';
  }
  finish(out, path);
}

void writeHyperparametersJson(const std::string& path, const ShapeBelief& belief) {
  const GpHyperparameters& h = belief.hyperparameters();
  std::ofstream out = openForWriting(path);
  out << "{\n  \"kernel\": \"squared exponential on chordal distance of unit directions\",\n"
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
  writePlyWithStd(result.mean_mesh_path, mesh.vertices, variance.cwiseSqrt(), mesh.faces);
  writePlyWithStd(result.cloud_path, cloud, standardDeviationAt(belief, cloud));
  writeHyperparametersJson(result.hyperparameters_path, belief);
  result.hyperparameters = belief.hyperparameters();
  result.centre = belief.centre();
  result.log_marginal_likelihood = belief.logMarginalLikelihood();
  return result;
}

}  // namespace tactex::estimation
