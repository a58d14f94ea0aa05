// IDEALIZED sensing: reads the oracle (see the header for why this is allowed here).
#include "tactex/sim/ideal_object_sensing.hpp"

#include <sstream>
#include <stdexcept>

#include "tactex/sim/oracle_slab_sensing.hpp"

namespace tactex::sim {

const robot::ParameterList<IdealSensingOptions>& IdealSensingOptions::parameters() {
  using robot::ValueRange;
  using O = IdealSensingOptions;
  static const robot::ParameterList<O> list = [] {
    robot::ParameterList<O> built("IdealSensingOptions");
    built
        .real("half_width", &O::half_width, "m", ValueRange::positive(),
              "half-width of the band one revolution senses about the contact plane")
        .integer("points_per_section", &O::points_per_section, "", ValueRange::atLeast(8),
                 "true surface points per explored section")
        .real("noise_sigma", &O::noise_sigma, "m", ValueRange::nonNegative(),
              "Gaussian noise added to each point");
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
  OracleSlab slab = oracleExploredSlab(oracle_, model_, joints_);
  slab.half_width = options_.half_width;
  section.axis = slab.normal;
  try {
    section.new_points =
        oracleSlabSurfacePoints(oracle_, slab, options_.points_per_section, rng_);
  } catch (const std::invalid_argument& error) {
    section.status = robot::SectionStatus::kNoContact;
    section.reason = error.what();
    section.all_points = all_points_;
    return section;
  }
  if (options_.noise_sigma > 0.0) {
    std::normal_distribution<double> noise(0.0, options_.noise_sigma);
    for (Eigen::Index i = 0; i < section.new_points.size(); ++i)
      section.new_points.data()[i] += noise(rng_);
  }
  Eigen::Matrix3Xd grown(3, all_points_.cols() + section.new_points.cols());
  grown << all_points_, section.new_points;
  all_points_ = std::move(grown);
  section.all_points = all_points_;
  section.status = robot::SectionStatus::kSensed;
  std::ostringstream reason;
  reason << section.new_points.cols() << " true surface points within " << options_.half_width
         << " m of the contact plane";
  section.reason = reason.str();
  return section;
}

Eigen::Isometry3d IdealObjectSensing::objectInHand() const {
  return oracle_.objectInHand();
}

}  // namespace tactex::sim
