// IDEALIZED sensing: reads the oracle (see the header for why this is allowed here).
#include "tactex/sim/ideal_object_sensing.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "tactex/sim/oracle_slab_sensing.hpp"

namespace tactex::sim {
namespace {

constexpr int kSupportDirections = 360;

}  // namespace

Eigen::Matrix3Xd rollerReachable(const Eigen::Matrix3Xd& band, const Eigen::Vector3d& axis,
                                 double depth) {
  if (band.cols() == 0) return Eigen::Matrix3Xd(3, 0);
  const Eigen::Vector3d u = axis.unitOrthogonal();
  const Eigen::Vector3d v = axis.cross(u);
  Eigen::Matrix<double, 2, Eigen::Dynamic> across(2, band.cols());
  across.row(0) = u.transpose() * band;
  across.row(1) = v.transpose() * band;
  Eigen::Matrix<double, Eigen::Dynamic, 2> directions(kSupportDirections, 2);
  for (int k = 0; k < kSupportDirections; ++k) {
    const double angle = 2.0 * M_PI * k / kSupportDirections;
    directions.row(k) << std::cos(angle), std::sin(angle);
  }
  const Eigen::MatrixXd reach = directions * across;  // directions x points
  const Eigen::VectorXd support = reach.rowwise().maxCoeff();
  std::vector<Eigen::Index> kept;
  for (Eigen::Index i = 0; i < band.cols(); ++i) {
    if (((reach.col(i) - support).array() >= -depth).any()) kept.push_back(i);
  }
  Eigen::Matrix3Xd out(3, static_cast<Eigen::Index>(kept.size()));
  for (std::size_t j = 0; j < kept.size(); ++j)
    out.col(static_cast<Eigen::Index>(j)) = band.col(kept[j]);
  return out;
}

Eigen::Matrix3Xd idealSectionPoints(const Oracle& oracle, const Eigen::Vector3d& axis,
                                    double centre, const IdealSensingOptions& options,
                                    std::mt19937_64& rng) {
  options.validate();
  if (!axis.allFinite() || std::abs(axis.norm() - 1.0) > 1e-9 || !std::isfinite(centre)) {
    throw std::invalid_argument(
        "idealSectionPoints: the section needs a unit axis and a finite centre");
  }
  const OracleSlab slab{axis, centre, options.half_width};
  // The band is well formed, so the only refusal left is a band that misses the object.
  const auto drawBand = [&](int count) -> Eigen::Matrix3Xd {
    try {
      return oracleSlabSurfacePoints(oracle, slab, count, rng);
    } catch (const std::invalid_argument&) {
      return Eigen::Matrix3Xd(3, 0);
    }
  };
  Eigen::Matrix3Xd points;
  if (!options.touchable_only) {
    points = drawBand(options.points_per_section);
  } else {
    const Eigen::Matrix3Xd band =
        drawBand(options.points_per_section * options.candidates_per_point);
    const Eigen::Matrix3Xd touched = rollerReachable(band, axis, options.contact_depth);
    // Keep points_per_section of them, spread like the draws (the band was sampled by area).
    const Eigen::Index keep = std::min<Eigen::Index>(options.points_per_section, touched.cols());
    points = touched.leftCols(keep);
  }
  if (options.noise_sigma > 0.0) {
    std::normal_distribution<double> noise(0.0, options.noise_sigma);
    for (Eigen::Index i = 0; i < points.size(); ++i)
      points.data()[i] += noise(rng);
  }
  return points;
}

const robot::ParameterList<IdealSensingOptions>& IdealSensingOptions::parameters() {
  using robot::ValueRange;
  using O = IdealSensingOptions;
  static const robot::ParameterList<O> list = [] {
    robot::ParameterList<O> built("IdealSensingOptions");
    built
        .real("half_width", &O::half_width, "m", ValueRange::positive(),
              "half-width of the band one revolution senses about the contact plane (half a "
              "scoring section)")
        .integer("points_per_section", &O::points_per_section, "", ValueRange::atLeast(8),
                 "true surface points per explored section")
        .real("noise_sigma", &O::noise_sigma, "m", ValueRange::nonNegative(),
              "Gaussian noise added to each point")
        .boolean("touchable_only", &O::touchable_only,
                 "keep only the band's points a straight roller with its gel can reach")
        .real("contact_depth", &O::contact_depth, "m", ValueRange::nonNegative(),
              "depth inside the support line that the gel still touches")
        .integer("candidates_per_point", &O::candidates_per_point, "", ValueRange::atLeast(1),
                 "band points drawn per kept point before the contact test");
    return built;
  }();
  return list;
}

void IdealSensingOptions::validate() const {
  parameters().validate(*this);
}

IdealObjectSensing::IdealObjectSensing(const Oracle& oracle, robot::GripperModel model,
                                       IdealSensingOptions options)
    : oracle_(oracle), model_(std::move(model)), options_(options), rng_(options.seed) {
  options_.validate();
  joints_ = Eigen::Matrix<double, robot::kJointCount, 1>::Zero();
  all_points_.resize(3, 0);
}

void IdealObjectSensing::observe(const robot::SensorFrame& frame) {
  robot::validateSensorFrame(frame, model_);
  joints_ = frame.joints;
}

void IdealObjectSensing::beginSection() {
  in_section_ = true;
}

robot::SensedSection IdealObjectSensing::endSection() {
  if (!in_section_) throw std::logic_error("IdealObjectSensing::endSection without beginSection");
  in_section_ = false;
  robot::SensedSection section;
  const OracleSlab slab = oracleExploredSlab(oracle_, model_, joints_);
  section.axis = slab.normal;
  section.all_points = all_points_;
  section.new_points = idealSectionPoints(oracle_, slab.normal, slab.centre, options_, rng_);
  if (section.new_points.cols() == 0) {
    std::ostringstream reason;
    reason << "the band within " << options_.half_width << " m of the contact plane (at "
           << slab.centre << " m along the roller axis) misses the object";
    section.status = robot::SectionStatus::kNoContact;
    section.reason = reason.str();
    return section;
  }
  Eigen::Matrix3Xd grown(3, all_points_.cols() + section.new_points.cols());
  grown << all_points_, section.new_points;
  all_points_ = std::move(grown);
  section.all_points = all_points_;
  section.status = robot::SectionStatus::kSensed;
  std::ostringstream reason;
  reason << section.new_points.cols() << " true surface points within " << options_.half_width
         << " m of the contact plane"
         << (options_.touchable_only ? " that a roller can touch" : "");
  section.reason = reason.str();
  return section;
}

Eigen::Isometry3d IdealObjectSensing::objectInHand() const {
  return oracle_.objectInHand();
}

}  // namespace tactex::sim
