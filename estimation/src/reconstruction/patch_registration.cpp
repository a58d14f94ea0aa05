// PCL point-to-plane ICP on recentred patches, followed by a check of the result: the
// point-to-plane Hessian at the solution tells which directions the geometry pins down.
// The step is PCL's symmetric point-to-plane linear least squares (Rusinkiewicz 2019: residual
// along the sum of both normals, rotation by half the angle on each side): closed form, no
// numerical derivatives. Whatever the weak directions of nearly round patches pick up is
// dropped afterwards (the seed, i.e. odometry, stands there) and gets zero information in the
// pose graph.
#include "tactex/estimation/reconstruction/patch_registration.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>
#include <pcl/registration/transformation_estimation_symmetric_point_to_plane_lls.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "flann_point_search.hpp"
#include "pcl_console.hpp"
#include "tactex/geometry/se3.hpp"

namespace tactex::estimation {
namespace {

using Cloud = pcl::PointCloud<pcl::PointNormal>;

pcl::PointNormal makePoint(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  pcl::PointNormal p;
  p.x = static_cast<float>(point.x());
  p.y = static_cast<float>(point.y());
  p.z = static_cast<float>(point.z());
  p.normal_x = static_cast<float>(normal.x());
  p.normal_y = static_cast<float>(normal.y());
  p.normal_z = static_cast<float>(normal.z());
  p.curvature = 0.0F;
  return p;
}

Eigen::Isometry3d translation(const Eigen::Vector3d& offset) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.translation() = offset;
  return motion;
}

// PCL's ICP with its last correspondences readable (a protected member): the pairs of the final
// iteration, taken before a step below the convergence thresholds, are the pairs at the result,
// so the statistics at the result need no second nearest-neighbour search.
class RecordingIcp : public pcl::IterativeClosestPoint<pcl::PointNormal, pcl::PointNormal, double> {
 public:
  [[nodiscard]] const pcl::Correspondences& lastCorrespondences() const {
    return *correspondences_;
  }
};

// Point-to-plane statistics of the (recentred) source under `motion` against the target.
struct FitStatistics {
  geometry::Matrix6d hessian = geometry::Matrix6d::Zero();  // sum of J^T J, J = [(p x n)^T, n^T]
  double rms = 0.0;
  int inliers = 0;
};

}  // namespace

const char* toString(RegistrationStatus status) {
  switch (status) {
    case RegistrationStatus::kConstrained:
      return "constrained";
    case RegistrationStatus::kPartiallyConstrained:
      return "partially constrained";
    case RegistrationStatus::kRejected:
      return "rejected";
  }
  return "unknown";
}

struct PatchRegistration::Impl {
  Cloud::Ptr target{new Cloud};
  Cloud::Ptr source{new Cloud};
  Cloud aligned;
  detail::FlannPointSearch::Ptr tree{new detail::FlannPointSearch};
  RecordingIcp icp;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;  // RMS distance of target points from the centre
  bool has_target = false;
  std::vector<int> index{0};
  std::vector<float> squared_distance{0.0F};

  void accumulate(const Eigen::Vector3d& p, const pcl::PointNormal& t, FitStatistics& stats,
                  double& sum_squared) const {
    const Eigen::Vector3d q(t.x, t.y, t.z);
    const Eigen::Vector3d n(t.normal_x, t.normal_y, t.normal_z);
    const double residual = n.dot(p - q);
    geometry::Vector6d jacobian;
    jacobian.head<3>() = p.cross(n);
    jacobian.tail<3>() = n;
    stats.hessian.noalias() += jacobian * jacobian.transpose();
    sum_squared += residual * residual;
    ++stats.inliers;
  }

  // Statistics over given source -> target pairs.
  FitStatistics evaluatePairs(const Eigen::Isometry3d& motion, const pcl::Correspondences& pairs) {
    FitStatistics stats;
    double sum_squared = 0.0;
    for (const pcl::Correspondence& pair : pairs) {
      const pcl::PointNormal& s = source->points[pair.index_query];
      accumulate(motion * Eigen::Vector3d(s.x, s.y, s.z), target->points[pair.index_match], stats,
                 sum_squared);
    }
    if (stats.inliers > 0) stats.rms = std::sqrt(sum_squared / stats.inliers);
    return stats;
  }

  // Statistics with each source point's nearest target point within max_distance.
  FitStatistics evaluate(const Eigen::Isometry3d& motion, double max_distance) {
    FitStatistics stats;
    double sum_squared = 0.0;
    const double max_squared = max_distance * max_distance;
    for (const pcl::PointNormal& s : source->points) {
      const Eigen::Vector3d p = motion * Eigen::Vector3d(s.x, s.y, s.z);
      pcl::PointNormal query = s;
      query.x = static_cast<float>(p.x());
      query.y = static_cast<float>(p.y());
      query.z = static_cast<float>(p.z());
      if (tree->nearestKSearch(query, 1, index, squared_distance) < 1) continue;
      if (squared_distance[0] > max_squared) continue;
      accumulate(p, target->points[index[0]], stats, sum_squared);
    }
    if (stats.inliers > 0) stats.rms = std::sqrt(sum_squared / stats.inliers);
    return stats;
  }
};

PatchRegistration::PatchRegistration(const RegistrationOptions& options)
    : options_(options), impl_(std::make_unique<Impl>()) {
  detail::quietPclConsole();
  if (!(options.max_correspondence_distance > 0.0) || !(options.capture_distance > 0.0) ||
      options.max_iterations < 1 || options.source_stride < 1 || !(options.residual_sigma > 0.0) ||
      !(options.search_epsilon >= 0.0)) {
    throw std::invalid_argument(
        "RegistrationOptions: capture_distance, max_correspondence_distance, residual_sigma must "
        "be > 0 and "
        "max_iterations, source_stride >= 1, search_epsilon >= 0");
  }
  auto& icp = impl_->icp;
  // Both clouds carry normals pointing out of the object, so none needs flipping.
  auto estimation =
      pcl::make_shared<pcl::registration::TransformationEstimationSymmetricPointToPlaneLLS<
          pcl::PointNormal, pcl::PointNormal, double>>();
  estimation->setEnforceSameDirectionNormals(false);
  icp.setTransformationEstimation(estimation);
  icp.setMaximumIterations(options.max_iterations);
  // Converged when a step moves less than 1 um and turns less than 1.4e-4 rad (0.008 deg),
  // a tenth of what one tactile pixel (0.6 mm at a 20 mm lever) resolves.
  icp.setTransformationEpsilon(1e-12);               // squared translation step, m^2
  icp.setTransformationRotationEpsilon(1.0 - 1e-8);  // cosine of the rotation step
  icp.setEuclideanFitnessEpsilon(1e-7);              // relative change of the mean error
}

PatchRegistration::~PatchRegistration() = default;
PatchRegistration::PatchRegistration(PatchRegistration&&) noexcept = default;
PatchRegistration& PatchRegistration::operator=(PatchRegistration&&) noexcept = default;

void PatchRegistration::setTarget(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
                                  const Eigen::Ref<const Eigen::Matrix3Xd>& normals) {
  if (points.cols() != normals.cols() || !points.allFinite() || !normals.allFinite()) {
    std::ostringstream message;
    message << "PatchRegistration::setTarget: " << points.cols() << " points and " << normals.cols()
            << " normals, expected equal counts of finite values";
    throw std::invalid_argument(message.str());
  }
  Impl& impl = *impl_;
  impl.centre =
      points.cols() > 0 ? Eigen::Vector3d(points.rowwise().mean()) : Eigen::Vector3d::Zero();
  impl.radius = points.cols() > 0
                    ? std::sqrt((points.colwise() - impl.centre).squaredNorm() / points.cols())
                    : 0.0;
  impl.target->clear();
  impl.target->reserve(points.cols());
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    impl.target->push_back(makePoint(points.col(i) - impl.centre, normals.col(i)));
  }
  impl.has_target = true;
  if (impl.target->empty()) return;
  impl.tree->setEpsilon(static_cast<float>(options_.search_epsilon));
  impl.tree->setInputCloud(impl.target);
  impl.icp.setInputTarget(impl.target);
  impl.icp.setSearchMethodTarget(impl.tree, true);
}

RegistrationResult PatchRegistration::align(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
                                            const Eigen::Ref<const Eigen::Matrix3Xd>& normals,
                                            const Eigen::Isometry3d& seed) {
  Impl& impl = *impl_;
  if (!impl.has_target) throw std::logic_error("PatchRegistration::align before setTarget");
  if (points.cols() != normals.cols()) {
    throw std::invalid_argument("PatchRegistration::align: point and normal counts differ");
  }
  RegistrationResult result;
  result.target_from_source = seed;

  // Source in the target's recentred coordinates; the seed becomes centred_seed there.
  const Eigen::Isometry3d to_centre = translation(-impl.centre);
  const Eigen::Isometry3d centred_seed = to_centre * seed;
  impl.source->clear();
  // Small patches (a firm, curved contact) keep enough points to pass min_points.
  const Eigen::Index stride = std::clamp<Eigen::Index>(
      points.cols() / std::max(1, options_.min_points), 1, options_.source_stride);
  for (Eigen::Index i = 0; i < points.cols(); i += stride) {
    impl.source->push_back(makePoint(points.col(i), normals.col(i)));
  }
  if (static_cast<int>(impl.source->size()) < options_.min_points ||
      static_cast<int>(impl.target->size()) < options_.min_points) {
    result.reason = "too few points";
    return result;
  }

  // PCL moves the source from its original coordinates; the guess carries the seed.
  impl.icp.setInputSource(impl.source);
  impl.icp.setMaxCorrespondenceDistance(options_.capture_distance);
  impl.icp.align(impl.aligned, centred_seed.matrix());
  const Eigen::Matrix4d coarse = impl.icp.getFinalTransformation();
  if (!coarse.allFinite()) {
    result.reason = "ICP diverged";
    return result;
  }
  impl.icp.setMaxCorrespondenceDistance(options_.max_correspondence_distance);
  impl.icp.align(impl.aligned, coarse);
  const Eigen::Matrix4d raw = impl.icp.getFinalTransformation();
  if (!raw.allFinite()) {
    result.reason = "ICP diverged";
    return result;
  }
  Eigen::Isometry3d centred = Eigen::Isometry3d::Identity();
  centred.linear() = Eigen::Quaterniond(raw.topLeftCorner<3, 3>()).normalized().toRotationMatrix();
  centred.translation() = raw.topRightCorner<3, 1>();

  // Statistics are taken with the source's own points moved, so express the correction as a
  // left twist in the recentred frame: centred = exp(xi) centred_seed.
  for (pcl::PointNormal& p : impl.source->points) {
    const Eigen::Vector3d moved = centred_seed * Eigen::Vector3d(p.x, p.y, p.z);
    p.x = static_cast<float>(moved.x());
    p.y = static_cast<float>(moved.y());
    p.z = static_cast<float>(moved.z());
  }
  const geometry::Vector6d correction = geometry::se3Log(centred * centred_seed.inverse());
  FitStatistics stats =
      impl.evaluatePairs(geometry::se3Exp(correction), impl.icp.lastCorrespondences());

  // Curvature per direction with translation scaled by the patch radius, so rotation and
  // translation eigenvalues compare in the same units.
  const double lever = std::max(impl.radius, 1e-3);
  geometry::Vector6d scale;
  scale << 1.0, 1.0, 1.0, lever, lever, lever;
  const geometry::Matrix6d scaled = scale.asDiagonal() * stats.hessian * scale.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<geometry::Matrix6d> eigen(scaled);
  const double largest = eigen.eigenvalues().maxCoeff();
  geometry::Matrix6d keep = geometry::Matrix6d::Zero();
  geometry::Vector6d kept_curvature = geometry::Vector6d::Zero();
  for (int k = 0; k < 6; ++k) {
    if (largest > 0.0 && eigen.eigenvalues()[k] >= options_.degeneracy_ratio * largest) {
      keep += eigen.eigenvectors().col(k) * eigen.eigenvectors().col(k).transpose();
      kept_curvature[k] = eigen.eigenvalues()[k];
      ++result.constrained_directions;
    }
  }
  const geometry::Vector6d projected =
      scale.asDiagonal() * (keep * scale.cwiseInverse().asDiagonal() * correction);
  if (result.constrained_directions < 6) {
    stats = impl.evaluate(geometry::se3Exp(projected), options_.max_correspondence_distance);
  }
  result.rms_residual = stats.rms;
  result.inlier_fraction = static_cast<double>(stats.inliers) / impl.source->size();

  if (result.constrained_directions == 0) {
    result.reason = "no direction constrained";
  } else if (result.inlier_fraction < options_.min_inlier_fraction) {
    result.reason = "too few inliers";
  } else if (result.rms_residual > options_.max_rms_residual) {
    result.reason = "residual too large";
  } else if (projected.head<3>().norm() > options_.max_correction_angle ||
             projected.tail<3>().norm() > options_.max_correction_translation) {
    result.reason = "correction beyond the plausible range";
  }
  if (*result.reason != '\0') return result;

  result.status = result.constrained_directions == 6 ? RegistrationStatus::kConstrained
                                                     : RegistrationStatus::kPartiallyConstrained;
  // centred_final = exp(projected) centred_seed; back to the caller's coordinates.
  const Eigen::Isometry3d centred_final = geometry::se3Exp(projected) * centred_seed;
  // Rotation back on SO(3): the seed's rounding must not pass into the result (callers invert
  // it by transposition).
  result.target_from_source = geometry::nearestRigid(to_centre.inverse() * centred_final);

  // Information in the recentred frame (unconstrained directions zeroed), then moved to the
  // target frame: eta = Ad(T(c)) xi.
  const geometry::Matrix6d scaled_information =
      eigen.eigenvectors() * kept_curvature.asDiagonal() * eigen.eigenvectors().transpose();
  const geometry::Matrix6d centred_information =
      scale.cwiseInverse().asDiagonal() * scaled_information * scale.cwiseInverse().asDiagonal() /
      (options_.residual_sigma * options_.residual_sigma);
  const geometry::Matrix6d ad_inverse = geometry::adjoint(to_centre);  // Ad(T(c))^-1 = Ad(T(-c))
  result.information = ad_inverse.transpose() * centred_information * ad_inverse;
  return result;
}

}  // namespace tactex::estimation
