// Exponential and logarithm maps of SO(3), written over a generic scalar so the trajectory
// optimizer can differentiate them with Eigen's forward-mode automatic differentiation. The
// small-angle branches keep values and derivatives finite at the identity, where every
// converged defect and terminal residual is evaluated.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace tactex::geometry {

// The cross-product matrix: skew(v) * w = v x w, for any 3-vector expression.
template <typename Derived>
Eigen::Matrix<typename Derived::Scalar, 3, 3> skew(const Eigen::MatrixBase<Derived>& v) {
  using Scalar = typename Derived::Scalar;
  Eigen::Matrix<Scalar, 3, 3> m;
  m << Scalar(0), -v.z(), v.y(), v.z(), Scalar(0), -v.x(), -v.y(), v.x(), Scalar(0);
  return m;
}

// Rodrigues' formula. Below 1e-6 rad the series to second order is exact in double precision.
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> expMap(const Eigen::Matrix<Scalar, 3, 1>& rotation_vector) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const Eigen::Matrix<Scalar, 3, 3> k = skew(rotation_vector);
  const Scalar angle_squared = rotation_vector.squaredNorm();
  Scalar a, b;  // sin(t)/t and (1 - cos(t))/t^2
  if (angle_squared < Scalar(1e-12)) {
    a = Scalar(1) - angle_squared / Scalar(6);
    b = Scalar(0.5) - angle_squared / Scalar(24);
  } else {
    const Scalar angle = sqrt(angle_squared);
    a = sin(angle) / angle;
    b = (Scalar(1) - cos(angle)) / angle_squared;
  }
  return Eigen::Matrix<Scalar, 3, 3>::Identity() + a * k + b * (k * k);
}

// Rotation vector of a rotation matrix, angle in [0, pi]. The angle comes from atan2 of the
// sine and cosine parts, which stays well conditioned where acos of the trace does not.
// Accurate for angles below pi - 1e-6; at exactly pi the axis is recovered from the
// symmetric part.
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 1> logMap(const Eigen::Matrix<Scalar, 3, 3>& r) {
  using std::atan2;
  using std::sqrt;
  const Eigen::Matrix<Scalar, 3, 1> sine_axis(Scalar(0.5) * (r(2, 1) - r(1, 2)),
                                              Scalar(0.5) * (r(0, 2) - r(2, 0)),
                                              Scalar(0.5) * (r(1, 0) - r(0, 1)));
  const Scalar cosine = Scalar(0.5) * (r.trace() - Scalar(1));
  const Scalar sine_squared = sine_axis.squaredNorm();
  if (sine_squared < Scalar(1e-12)) {
    if (cosine > Scalar(0)) {
      // theta / sin(theta) = 1 + theta^2 / 6 + ..., and theta^2 ~ sin^2 here.
      return (Scalar(1) + sine_squared / Scalar(6)) * sine_axis;
    }
    // Half-turn: R = 2 a a^T - I, so the largest diagonal of (R + I) / 2 picks a stable axis.
    const Eigen::Matrix<Scalar, 3, 3> outer =
        Scalar(0.5) * (r + Eigen::Matrix<Scalar, 3, 3>::Identity());
    int column = 0;
    if (outer(1, 1) > outer(column, column)) column = 1;
    if (outer(2, 2) > outer(column, column)) column = 2;
    Eigen::Matrix<Scalar, 3, 1> axis = outer.col(column) / sqrt(outer(column, column));
    if (axis.dot(sine_axis) < Scalar(0)) axis = -axis;  // near pi the sine part keeps the sign
    return Scalar(M_PI) * axis;
  }
  const Scalar sine = sqrt(sine_squared);
  const Scalar angle = atan2(sine, cosine);
  return (angle / sine) * sine_axis;
}

// Right Jacobian of the exponential map: Exp(v + dv) = Exp(v) * Exp(rightJacobian(v) * dv)
// to first order.
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> rightJacobian(const Eigen::Matrix<Scalar, 3, 1>& v) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const Eigen::Matrix<Scalar, 3, 3> k = skew(v);
  const Scalar angle_squared = v.squaredNorm();
  Scalar a, b;  // (1 - cos t) / t^2 and (t - sin t) / t^3
  if (angle_squared < Scalar(1e-10)) {
    a = Scalar(0.5) - angle_squared / Scalar(24);
    b = Scalar(1.0 / 6.0) - angle_squared / Scalar(120);
  } else {
    const Scalar angle = sqrt(angle_squared);
    a = (Scalar(1) - cos(angle)) / angle_squared;
    b = (angle - sin(angle)) / (angle_squared * angle);
  }
  return Eigen::Matrix<Scalar, 3, 3>::Identity() - a * k + b * (k * k);
}

// Inverse of rightJacobian: d Log(R) = rightJacobianInverse(Log R) * delta for R * Exp(delta).
// Valid below a half-turn.
template <typename Scalar>
Eigen::Matrix<Scalar, 3, 3> rightJacobianInverse(const Eigen::Matrix<Scalar, 3, 1>& v) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const Eigen::Matrix<Scalar, 3, 3> k = skew(v);
  const Scalar angle_squared = v.squaredNorm();
  Scalar c;  // 1 / t^2 - (1 + cos t) / (2 t sin t)
  if (angle_squared < Scalar(1e-10)) {
    c = Scalar(1.0 / 12.0) + angle_squared / Scalar(720);
  } else {
    const Scalar angle = sqrt(angle_squared);
    c = Scalar(1) / angle_squared - (Scalar(1) + cos(angle)) / (Scalar(2) * angle * sin(angle));
  }
  return Eigen::Matrix<Scalar, 3, 3>::Identity() + Scalar(0.5) * k + c * (k * k);
}

// Rotation angle of a rotation matrix in [0, pi] (rad).
inline double rotationAngle(const Eigen::Matrix3d& rotation) {
  return logMap<double>(rotation).norm();
}

// Geodesic distance between two orientations: the angle of a^T b in [0, pi] (rad).
inline double angularDistance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return rotationAngle(a.transpose() * b);
}

inline Eigen::Matrix3d rotationAboutZ(double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace tactex::geometry
