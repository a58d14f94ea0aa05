// Shared data and the scikit-learn bridge of the shape-belief tests.
#pragma once

#include <Eigen/Core>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "tactex/estimation/belief/gp_hyperparameters.hpp"

namespace tactex::estimation::testing {

// Points of a sphere scanned along three sections: bands of half-width `half_width` (m) about
// the great circles normal to x, y and z, radial noise of standard deviation `noise` (m).
inline Eigen::Matrix3Xd sphereBands(const Eigen::Vector3d& centre, double radius, int per_band,
                                    double half_width, double noise, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  std::uniform_real_distribution<double> height(-half_width, half_width);
  std::normal_distribution<double> depth(0.0, noise);
  Eigen::Matrix3Xd points(3, 3 * per_band);
  for (int band = 0; band < 3; ++band) {
    const Eigen::Vector3d axis = Eigen::Vector3d::Unit(band);
    const Eigen::Vector3d e1 = Eigen::Vector3d::Unit((band + 1) % 3);
    const Eigen::Vector3d e2 = Eigen::Vector3d::Unit((band + 2) % 3);
    for (int i = 0; i < per_band; ++i) {
      const double theta = angle(rng);
      const Eigen::Vector3d u =
          (std::cos(theta) * e1 + std::sin(theta) * e2 + height(rng) / radius * axis).normalized();
      points.col(band * per_band + i) = centre + (radius + depth(rng)) * u;
    }
  }
  return points;
}

inline Eigen::Matrix3Xd randomDirections(int count, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::Matrix3Xd d(3, count);
  for (int i = 0; i < count; ++i) {
    d.col(i) = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
  }
  return d;
}

// Runs tests/belief/sklearn_reference.py with Debian's python; throws (making the test fail)
// with the script's message when it fails, e.g. when python3-sklearn is missing.
class SklearnReference {
 public:
  SklearnReference() {
    directory_ = std::filesystem::temp_directory_path() /
                 ("tactex_sklearn_" + std::to_string(reinterpret_cast<std::uintptr_t>(this)) + "_" +
                  std::to_string(std::rand()));
    std::filesystem::create_directories(directory_);
  }
  ~SklearnReference() {
    std::error_code ignored;
    std::filesystem::remove_all(directory_, ignored);
  }
  SklearnReference(const SklearnReference&) = delete;
  SklearnReference& operator=(const SklearnReference&) = delete;

  static std::string script() {
    return (std::filesystem::path(TACTEX_SOURCE_DIR) / "tests/belief/sklearn_reference.py")
        .string();
  }

  void writeMatrix(const std::string& name, const Eigen::MatrixXd& m) const {
    std::ofstream out(directory_ / name);
    out << std::setprecision(17);
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      for (Eigen::Index j = 0; j < m.cols(); ++j)
        out << (j ? " " : "") << m(i, j);
      out << '\n';
    }
  }

  void writeData(const Eigen::Matrix3Xd& directions, const Eigen::VectorXd& radii,
                 const GpHyperparameters& h, const GpHyperparameterBounds& b,
                 const std::map<std::string, double>& extra = {}) const {
    writeMatrix("directions.txt", directions.transpose());
    writeMatrix("radii.txt", radii);
    std::ofstream out(directory_ / "params.txt");
    out << std::setprecision(17) << "length_scale " << h.length_scale << "\nsignal_variance "
        << h.signal_variance << "\nnoise_variance " << h.noise_variance << "\nmean " << h.mean
        << "\nmin_length_scale " << b.min_length_scale << "\nmax_length_scale "
        << b.max_length_scale << "\nmin_signal_variance " << b.min_signal_variance
        << "\nmax_signal_variance " << b.max_signal_variance << "\nmin_noise_variance "
        << b.min_noise_variance << "\nmax_noise_variance " << b.max_noise_variance << "\n";
    for (const auto& [key, value] : extra)
      out << key << ' ' << value << '\n';
  }

  void run(const std::string& mode) const {
    const std::string log = (directory_ / "log.txt").string();
    const std::string command = "/usr/bin/python3 " + script() + " " + mode + " " +
                                directory_.string() + " > " + log + " 2>&1";
    const int status = std::system(command.c_str());
    if (status != 0) {
      std::ifstream in(log);
      std::stringstream text;
      text << in.rdbuf();
      throw std::runtime_error("scikit-learn reference failed (" + command + "): " + text.str());
    }
  }

  [[nodiscard]] std::map<std::string, double> result() const {
    std::ifstream in(directory_ / "result.txt");
    std::map<std::string, double> values;
    std::string key;
    double value = 0.0;
    while (in >> key >> value)
      values[key] = value;
    return values;
  }

  [[nodiscard]] Eigen::VectorXd readVector(const std::string& name) const {
    std::ifstream in(directory_ / name);
    std::vector<double> values;
    double v = 0.0;
    while (in >> v)
      values.push_back(v);
    return Eigen::Map<Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
  }

 private:
  std::filesystem::path directory_;
};

}  // namespace tactex::estimation::testing
