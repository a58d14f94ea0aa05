#include "tactex/evaluation/belief_calibration.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "tactex/evaluation/paper_mode_mission.hpp"
#include "tactex/sim/canonical_objects.hpp"
#include "tactex/sim/insertion_error.hpp"

namespace tactex::evaluation {
namespace {

// Rays per block of the crossing search: three (block x faces) products stay in cache-sized
// pieces instead of one matrix per direction set.
constexpr Eigen::Index kRayBlock = 128;

// The q-th quantile (0..1) of `values` by the nearest-rank rule; `values` is reordered.
double quantile(std::vector<double>& values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto rank =
      static_cast<std::size_t>(std::clamp(std::ceil(q * static_cast<double>(values.size())) - 1.0,
                                          0.0, static_cast<double>(values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rank),
                   values.end());
  return values[rank];
}

std::uint64_t rowSeed(std::uint64_t seed, std::uint64_t task, int points) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(task), static_cast<std::uint32_t>(task >> 32),
                         static_cast<std::uint32_t>(points)};
  std::uint32_t words[2];
  sequence.generate(words, words + 2);
  return (static_cast<std::uint64_t>(words[0]) << 32) | words[1];
}

}  // namespace

Eigen::Matrix3Xd sphereDirections(int count) {
  if (count < 1) {
    throw std::invalid_argument("sphereDirections: count " + std::to_string(count) +
                                ", expected at least 1");
  }
  // Equal steps in z give equal areas (Archimedes); the golden angle spreads the azimuths.
  const double golden_angle = M_PI * (3.0 - std::sqrt(5.0));
  Eigen::Matrix3Xd directions(3, count);
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / count;
    const double ring = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double azimuth = golden_angle * i;
    directions.col(i) << ring * std::cos(azimuth), ring * std::sin(azimuth), z;
  }
  return directions;
}

Eigen::VectorXd outermostCrossings(const geometry::TriangleMesh& mesh,
                                   const Eigen::Vector3d& centre,
                                   const Eigen::Matrix3Xd& directions) {
  geometry::requireValidIndices(mesh, "outermostCrossings");
  const Eigen::Index faces = mesh.faceCount();
  // Moller-Trumbore with the ray's origin fixed: for a face with corner a and edges e1, e2,
  // s = origin - a and q = s x e1, every term is a dot product of the direction d with a
  // per-face vector, so a block of rays against all faces is three matrix products:
  //   det = d . (e2 x e1),  u det = d . (e2 x s),  v det = d . q,  t det = e2 . q.
  Eigen::Matrix3Xd determinant_normal(3, faces), u_normal(3, faces), v_normal(3, faces);
  Eigen::RowVectorXd t_numerator(faces);
  for (Eigen::Index f = 0; f < faces; ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f));
    const Eigen::Vector3d e1 = mesh.vertices.col(mesh.faces(1, f)) - a;
    const Eigen::Vector3d e2 = mesh.vertices.col(mesh.faces(2, f)) - a;
    const Eigen::Vector3d s = centre - a;
    const Eigen::Vector3d q = s.cross(e1);
    determinant_normal.col(f) = e2.cross(e1);
    u_normal.col(f) = e2.cross(s);
    v_normal.col(f) = q;
    t_numerator(f) = e2.dot(q);
  }
  const Eigen::Index n = directions.cols();
  Eigen::VectorXd radius = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  Eigen::MatrixXd det, u, v;
  for (Eigen::Index start = 0; start < n; start += kRayBlock) {
    const Eigen::Index width = std::min(kRayBlock, n - start);
    const auto block = directions.middleCols(start, width);
    det.noalias() = block.transpose() * determinant_normal;
    u.noalias() = block.transpose() * u_normal;
    v.noalias() = block.transpose() * v_normal;
    for (Eigen::Index i = 0; i < width; ++i) {
      double outermost = -1.0;
      for (Eigen::Index f = 0; f < faces; ++f) {
        const double d = det(i, f);
        if (d == 0.0) continue;  // the ray runs parallel to the face
        const double bu = u(i, f) / d;
        const double bv = v(i, f) / d;
        if (bu < 0.0 || bv < 0.0 || bu + bv > 1.0) continue;
        outermost = std::max(outermost, t_numerator(f) / d);
      }
      if (outermost > 0.0) radius(start + i) = outermost;
    }
  }
  return radius;
}

const char* toString(CalibrationPoints points) {
  return points == CalibrationPoints::kSurface ? "surface" : "outline";
}

CalibrationPoints parseCalibrationPoints(const std::string& text) {
  if (text == "surface") return CalibrationPoints::kSurface;
  if (text == "outline") return CalibrationPoints::kOutline;
  throw std::invalid_argument("calibration points '" + text + "', expected surface or outline");
}

Eigen::Matrix3Xd trueSurfacePoints(const geometry::TriangleMesh& mesh,
                                   const Eigen::Vector3d& centre, CalibrationPoints which,
                                   int count, std::mt19937_64& rng) {
  if (count < 1) {
    throw std::invalid_argument("trueSurfacePoints: count " + std::to_string(count) +
                                ", expected at least 1");
  }
  geometry::requireValidIndices(mesh, "trueSurfacePoints");
  std::vector<double> cumulative(static_cast<std::size_t>(mesh.faceCount()));
  double area = 0.0;
  for (int f = 0; f < mesh.faceCount(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, f));
    area += 0.5 * (mesh.vertices.col(mesh.faces(1, f)) - a)
                      .cross(mesh.vertices.col(mesh.faces(2, f)) - a)
                      .norm();
    cumulative[static_cast<std::size_t>(f)] = area;
  }
  if (!(area > 0.0)) throw std::invalid_argument("trueSurfacePoints: the mesh has no area");
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto draw = [&] {
    const double pick = unit(rng) * area;
    const auto face = static_cast<int>(std::min<std::ptrdiff_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin(),
        mesh.faceCount() - 1));
    // Uniform over the triangle: sqrt of one draw folds the square onto it without bias.
    const double root = std::sqrt(unit(rng));
    const double b = unit(rng);
    const Eigen::Vector3d a = mesh.vertices.col(mesh.faces(0, face));
    return Eigen::Vector3d((1.0 - root) * a +
                           root * (1.0 - b) * mesh.vertices.col(mesh.faces(1, face)) +
                           root * b * mesh.vertices.col(mesh.faces(2, face)));
  };
  Eigen::Matrix3Xd points(3, count);
  if (which == CalibrationPoints::kSurface) {
    for (int i = 0; i < count; ++i)
      points.col(i) = draw();
    return points;
  }
  // Outline points: drawn in batches, kept when nothing of the surface lies farther out along
  // their ray. The tolerance covers the crossing's own rounding, far below a sensor's noise.
  const double tolerance = 1e-9 * std::max(1.0, mesh.bounds().diagonal().norm());
  int kept = 0;
  for (int round = 0; kept < count; ++round) {
    if (round > 1000) {
      throw std::invalid_argument(
          "trueSurfacePoints: fewer than one in a thousand surface points is on the outline seen "
          "from the centre; is the centre inside the object?");
    }
    const int batch = std::max(64, 2 * (count - kept));
    Eigen::Matrix3Xd candidates(3, batch);
    for (int i = 0; i < batch; ++i)
      candidates.col(i) = draw();
    Eigen::Matrix3Xd rays = candidates.colwise() - centre;
    const Eigen::VectorXd radii = rays.colwise().norm().transpose();
    for (int i = 0; i < batch; ++i)
      rays.col(i) /= std::max(radii(i), 1e-300);
    const Eigen::VectorXd outline = outermostCrossings(mesh, centre, rays);
    for (int i = 0; i < batch && kept < count; ++i) {
      if (std::isfinite(outline(i)) && radii(i) >= outline(i) - tolerance) {
        points.col(kept++) = candidates.col(i);
      }
    }
  }
  return points;
}

BeliefCalibration compareWithOutline(const estimation::ShapeBelief& belief,
                                     const Eigen::Matrix3Xd& directions,
                                     const Eigen::VectorXd& truth) {
  if (directions.cols() != truth.size()) {
    std::ostringstream message;
    message << "compareWithOutline: " << directions.cols() << " directions but " << truth.size()
            << " true radii";
    throw std::invalid_argument(message.str());
  }
  Eigen::VectorXd mean, variance;
  belief.predict(directions, mean, variance);
  const double noise = belief.hyperparameters().noise_variance;
  BeliefCalibration result;
  std::vector<double> errors, overshoots, deviations;
  int inside = 0, inside_noisy = 0, confidently_wrong = 0;
  constexpr double kConfidentBand = 1e-3;  // m: 2 sd below the hole's default clearance
  for (Eigen::Index i = 0; i < truth.size(); ++i) {
    if (!std::isfinite(truth(i))) {
      ++result.missed;
      continue;
    }
    const double error = mean(i) - truth(i);
    const double sd = std::sqrt(std::max(variance(i), 0.0));
    const double noisy_sd = std::sqrt(std::max(variance(i), 0.0) + noise);
    inside += std::abs(error) <= 2.0 * sd ? 1 : 0;
    inside_noisy += std::abs(error) <= 2.0 * noisy_sd ? 1 : 0;
    confidently_wrong += (2.0 * sd < kConfidentBand && std::abs(error) > 2.0 * sd) ? 1 : 0;
    errors.push_back(std::abs(error));
    overshoots.push_back(std::max(error, 0.0));
    deviations.push_back(sd);
  }
  result.directions = static_cast<int>(errors.size());
  if (result.directions == 0) {
    throw std::invalid_argument("compareWithOutline: no direction has a true outline radius");
  }
  const double count = result.directions;
  result.coverage = inside / count;
  result.coverage_noisy = inside_noisy / count;
  result.confidently_wrong = confidently_wrong / count;
  result.max_error = *std::max_element(errors.begin(), errors.end());
  result.median_error = quantile(errors, 0.5);
  result.p90_error = quantile(errors, 0.9);
  result.p90_overshoot = quantile(overshoots, 0.9);
  result.median_sd = quantile(deviations, 0.5);
  result.p90_sd = quantile(deviations, 0.9);
  return result;
}

namespace {

// Scores a belief's samples against the task's hole, as the missions do, and asks the truth
// about the best orientation. The belief and the mesh share the object frame's origin.
class BestOrientationJudge {
 public:
  BestOrientationJudge(const sim::InsertionTask& task, int samples)
      : scorer_(paperModeScorerModel(task)), truth_(task.mesh, task.hole), samples_(samples) {}

  void judge(const estimation::ShapeBelief& belief, std::mt19937_64& rng,
             BeliefCalibrationRow& row) {
    estimation::SurfaceSamples samples = belief.sample(scorer_.model().sharedGrid(), samples_, rng);
    samples.holdRadiiAtLeast();
    scorer_.scoreOrientations(samples, scores_);
    const int best = estimation::bestOrientation(scores_);
    row.best_fit_probability = scores_.fit_probability[best];
    row.best_true_error = truth_.insertionError(scorer_.orientations().rotation(best));
  }

 private:
  estimation::FitScorer scorer_;
  sim::InsertionErrorEvaluator truth_;
  estimation::OrientationScores scores_;
  int samples_;
};

}  // namespace

std::vector<BeliefCalibrationRow> evaluateBeliefCalibration(
    const BeliefCalibrationSettings& settings,
    const std::function<void(const BeliefCalibrationRow&)>& progress) {
  if (settings.point_counts.empty() || settings.seeds.empty()) {
    throw std::invalid_argument("evaluateBeliefCalibration: need at least one task and one count");
  }
  for (int count : settings.point_counts) {
    if (count < 8) {
      throw std::invalid_argument("evaluateBeliefCalibration: point count " +
                                  std::to_string(count) + ", expected at least 8");
    }
  }
  estimation::ShapeBeliefOptions options = settings.belief;
  options.centre = Eigen::Vector3d::Zero();
  options.validate();
  const Eigen::Matrix3Xd directions = sphereDirections(settings.directions);
  std::vector<BeliefCalibrationRow> rows;
  if (settings.score_samples == 1 || settings.score_samples < 0) {
    throw std::invalid_argument("evaluateBeliefCalibration: score_samples " +
                                std::to_string(settings.score_samples) +
                                ", expected 0 (no scoring) or at least 2");
  }
  for (std::uint64_t task_seed : settings.seeds) {
    const sim::InsertionTask task = sim::generateTask(task_seed);
    const Eigen::VectorXd truth =
        outermostCrossings(task.mesh, Eigen::Vector3d::Zero(), directions);
    std::optional<BestOrientationJudge> judge;
    if (settings.score_samples > 0) judge.emplace(task, settings.score_samples);
    for (int count : settings.point_counts) {
      BeliefCalibrationRow row;
      row.task_seed = task_seed;
      row.points = count;
      std::mt19937_64 rng(rowSeed(settings.seed, task_seed, count));
      try {
        const Eigen::Matrix3Xd points =
            trueSurfacePoints(task.mesh, Eigen::Vector3d::Zero(), settings.points, count, rng);
        estimation::ShapeBelief belief(options);
        const auto started = std::chrono::steady_clock::now();
        belief.fit(points, rng);
        row.fit_seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        row.hyperparameters = belief.hyperparameters();
        row.calibration = compareWithOutline(belief, directions, truth);
        if (judge) judge->judge(belief, rng, row);
      } catch (const std::exception& failure) {
        row.error = failure.what();
      }
      rows.push_back(row);
      if (progress) progress(rows.back());
    }
  }
  return rows;
}

}  // namespace tactex::evaluation
