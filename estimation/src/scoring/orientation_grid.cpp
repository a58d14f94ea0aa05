#include "tactex/estimation/scoring/orientation_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace tactex::estimation {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// Number of steps of `step_deg` in `span_deg`, required to be whole.
int wholeSteps(double span_deg, double step_deg, const char* what) {
  if (!(step_deg > 0.0) || !std::isfinite(step_deg)) {
    throw std::invalid_argument(std::string("OrientationGrid: ") + what + " step " +
                                std::to_string(step_deg) + " deg, expected > 0");
  }
  const double steps = span_deg / step_deg;
  const double rounded = std::round(steps);
  if (std::abs(steps - rounded) > 1e-9 || rounded < 1.0) {
    throw std::invalid_argument(std::string("OrientationGrid: ") + what + " step " +
                                std::to_string(step_deg) + " deg does not divide " +
                                std::to_string(span_deg) + " deg");
  }
  return static_cast<int>(rounded);
}

// Upper hemisphere with a tie-break on the equator, so exactly one of u and -u is upper.
// Grid directions on the equator carry rounding in z (cos(pi / 2) = 6e-17), hence the margin.
bool isUpper(const Eigen::Vector3d& u) {
  if (std::abs(u.z()) > 1e-12) return u.z() > 0.0;
  if (std::abs(u.y()) > 1e-12) return u.y() > 0.0;
  return u.x() > 0.0;
}

Eigen::Matrix3d flipAboutX() {
  return Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

Eigen::Vector3d fromPolar(double polar, double azimuth) {
  return {std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth),
          std::cos(polar)};
}

}  // namespace

Eigen::Matrix3d tiltForAxis(const Eigen::Vector3d& axis_in_object) {
  const double norm = axis_in_object.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) {
    throw std::invalid_argument("tiltForAxis: the axis must be a finite non-zero vector");
  }
  const Eigen::Vector3d u = axis_in_object / norm;
  if (!isUpper(u)) return flipAboutX() * tiltForAxis(-u);
  return Eigen::Quaterniond::FromTwoVectors(u, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

OrientationGrid::OrientationGrid(std::vector<Eigen::Matrix3d> tilts, int axial_count)
    : tilts_(std::move(tilts)), mirror_(tilts_.size(), -1), axial_count_(axial_count) {
  // Pair every tilt with its upside-down twin: the scorer reuses the twin's contours.
  const Eigen::Matrix3d flip = flipAboutX();
  for (std::size_t a = 0; a < tilts_.size(); ++a) {
    if (mirror_[a] >= 0) continue;
    const Eigen::Matrix3d flipped = flip * tilts_[a];
    for (std::size_t b = 0; b < tilts_.size(); ++b) {
      if (b != a && (tilts_[b] - flipped).cwiseAbs().maxCoeff() < 1e-9) {
        mirror_[a] = static_cast<int>(b);
        mirror_[b] = static_cast<int>(a);
        break;
      }
    }
  }
}

OrientationGrid OrientationGrid::fromTilts(std::vector<Eigen::Matrix3d> tilts, int axial_count) {
  if (tilts.empty()) throw std::invalid_argument("OrientationGrid: no tilts given");
  if (axial_count < 1) {
    throw std::invalid_argument("OrientationGrid: axial count " + std::to_string(axial_count) +
                                ", expected >= 1");
  }
  for (std::size_t t = 0; t < tilts.size(); ++t) {
    const Eigen::Matrix3d& m = tilts[t];
    const double orthogonality = (m.transpose() * m - Eigen::Matrix3d::Identity()).norm();
    if (!m.allFinite() || orthogonality > 1e-9 || m.determinant() < 0.0) {
      throw std::invalid_argument("OrientationGrid: tilt " + std::to_string(t) +
                                  " is not a rotation matrix");
    }
  }
  return OrientationGrid(std::move(tilts), axial_count);
}

OrientationGrid OrientationGrid::tiltGrid(double tilt_step_deg, double axial_step_deg) {
  const int rings = wholeSteps(180.0, tilt_step_deg, "tilt");
  const int axial = wholeSteps(360.0, axial_step_deg, "axial");
  const double step = tilt_step_deg * M_PI / 180.0;
  std::vector<Eigen::Matrix3d> tilts;
  for (int r = 0; r <= rings; ++r) {
    const double polar = r * step;
    // An even count on every ring keeps the grid closed under u -> -u (the azimuths of ring
    // rings - r are those of ring r turned by pi), so every tilt has its mirror.
    const int upper_ring = std::min(r, rings - r);
    const int count =
        upper_ring == 0
            ? 1
            : 2 * std::max(1, static_cast<int>(std::lround(180.0 * std::sin(upper_ring * step) /
                                                           tilt_step_deg)));
    const double offset = (r > rings - r) ? M_PI : 0.0;
    for (int k = 0; k < count; ++k) {
      tilts.push_back(tiltForAxis(fromPolar(polar, offset + kTwoPi * k / count)));
    }
  }
  return OrientationGrid(std::move(tilts), axial);
}

OrientationGrid OrientationGrid::nearUniform(double resolution_deg, double axial_step_deg) {
  if (!(resolution_deg > 0.0 && resolution_deg <= 90.0)) {
    throw std::invalid_argument("OrientationGrid: resolution " + std::to_string(resolution_deg) +
                                " deg, expected in (0, 90]");
  }
  const int axial = wholeSteps(360.0, axial_step_deg, "axial");
  const double resolution = resolution_deg * M_PI / 180.0;
  // Half of the sphere's area 4 pi over one cell of resolution^2, in the upper hemisphere.
  const int half = std::max(1, static_cast<int>(std::lround(kTwoPi / (resolution * resolution))));
  const double golden_angle = M_PI * (3.0 - std::sqrt(5.0));
  std::vector<Eigen::Matrix3d> tilts;
  tilts.reserve(2 * static_cast<std::size_t>(half));
  for (int i = 0; i < half; ++i) {
    const double z = 1.0 - (i + 0.5) / half;  // equal-area heights in (0, 1)
    const Eigen::Vector3d u = fromPolar(std::acos(z), golden_angle * i);
    tilts.push_back(tiltForAxis(u));
    tilts.push_back(tiltForAxis(-u));
  }
  return OrientationGrid(std::move(tilts), axial);
}

double OrientationGrid::axialAngle(int axial) const {
  return kTwoPi * axial / axial_count_;
}

Eigen::Matrix3d OrientationGrid::rotation(int orientation) const {
  if (orientation < 0 || orientation >= size()) {
    throw std::out_of_range("OrientationGrid: orientation " + std::to_string(orientation) +
                            " outside [0, " + std::to_string(size()) + ")");
  }
  return Eigen::AngleAxisd(axialAngle(axialOf(orientation)), Eigen::Vector3d::UnitZ())
             .toRotationMatrix() *
         tilts_[static_cast<std::size_t>(tiltOf(orientation))];
}

Eigen::Quaterniond OrientationGrid::quaternion(int orientation) const {
  return Eigen::Quaterniond(rotation(orientation)).normalized();
}

OrientationAngles OrientationGrid::angles(int orientation) const {
  const Eigen::Matrix3d r = rotation(orientation);
  // World z expressed in the object frame: the object direction along the insertion axis.
  const Eigen::Vector3d axis = r.transpose().col(2);
  OrientationAngles out;
  out.tilt_polar = std::acos(std::clamp(axis.z(), -1.0, 1.0));
  out.tilt_azimuth = std::atan2(axis.y(), axis.x());
  out.axial = axialAngle(axialOf(orientation));
  return out;
}

}  // namespace tactex::estimation
