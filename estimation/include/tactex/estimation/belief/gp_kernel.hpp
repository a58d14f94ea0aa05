// Covariance families of the shape belief's Gaussian process r = f(u) over unit directions.
// Each is a function of the chordal distance d = |u - v| between directions, so it wraps in
// azimuth and has no special poles, and each is positive definite on the sphere because it is
// in the 3-D space the sphere sits in:
//
//   squared_exponential  s^2 exp(-d^2 / (2 l^2))                        (the paper's)
//   matern52             s^2 (1 + a + a^2 / 3) exp(-a),  a = sqrt(5) d / l
//   matern32             s^2 (1 + a) exp(-a),            a = sqrt(3) d / l
//
// The squared exponential's samples are infinitely smooth, so a step in the radius (the edge of
// an arm) pulls its length scale down everywhere or is smoothed over. The Matern samples are
// twice (5/2) or once (3/2) differentiable: they follow a sharper edge at the same length
// scale, and their heavier spectral tails keep the variance between data points honest.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace tactex::estimation {

enum class GpKernel { kSquaredExponential, kMatern52, kMatern32 };

// "squared_exponential", "matern52", "matern32", in the enum's order.
[[nodiscard]] const std::vector<std::string>& gpKernelNames();
[[nodiscard]] const std::string& toString(GpKernel kernel);
// Throws std::invalid_argument naming the text and the known names.
[[nodiscard]] GpKernel parseGpKernel(const std::string& name);

// out(i, j) = k(a_i, b_j) for the family, length scale l (chordal, dimensionless) and signal
// variance s^2 (m^2). Throws std::invalid_argument when out has the wrong size.
void gpCovariance(GpKernel kernel, const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b,
                  double length_scale, double signal_variance, Eigen::Ref<Eigen::MatrixXd> out);

}  // namespace tactex::estimation
